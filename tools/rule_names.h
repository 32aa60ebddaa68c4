// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The names the command line, its JSON and the benchmarks give the rules of
// the library's enumerations: one table per enumeration, read both ways, so
// that an option's choices, the parsing of its value and the "parameters"
// the JSON reports cannot drift apart.

#ifndef REEB_SKELETON_TOOLS_RULE_NAMES_H
#define REEB_SKELETON_TOOLS_RULE_NAMES_H

#include <Reeb_skeleton/Curvature/Tailor_curvature.h>
#include <Reeb_skeleton/Feature_points/crossed_extrema_feature_points.h>
#include <Reeb_skeleton/Feature_points/feature_point_policies.h>
#include <Reeb_skeleton/Refinement/Constriction_options.h>
#include <Reeb_skeleton/Segmentation/merge_parts.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace reeb_skeleton_cli {

namespace RS = Reeb_skeleton;

/// `table`: the enumeration's values with their names, the default first
/// (the order of the option's help).
template <class Enum>
struct Rule_names;

template <>
struct Rule_names<RS::Extrema_rule>
{
  static constexpr std::pair<RS::Extrema_rule, const char*> table[] = {{RS::Extrema_rule::persistent, "persistent"},
                                                                       {RS::Extrema_rule::literal, "literal"}};
};

template <>
struct Rule_names<RS::Extrema_crossing>
{
  static constexpr std::pair<RS::Extrema_crossing, const char*> table[] = {
    {RS::Extrema_crossing::epsilon_ball_cap_or_sum, "sum"},
    {RS::Extrema_crossing::epsilon_ball_or_cap, "cap"},
    {RS::Extrema_crossing::epsilon_ball, "ball"}};
};

template <>
struct Rule_names<RS::Constriction_rule>
{
  static constexpr std::pair<RS::Constriction_rule, const char*> table[] = {
    {RS::Constriction_rule::narrowing, "narrowing"}, {RS::Constriction_rule::concavity, "concavity"}};
};

template <>
struct Rule_names<RS::Feature_region_rule>
{
  static constexpr std::pair<RS::Feature_region_rule, const char*> table[] = {
    {RS::Feature_region_rule::scale_discs, "discs"}, {RS::Feature_region_rule::components, "components"}};
};

template <>
struct Rule_names<RS::Tailor_measure>
{
  static constexpr std::pair<RS::Tailor_measure, const char*> table[] = {{RS::Tailor_measure::centroid, "centroid"},
                                                                         {RS::Tailor_measure::length, "length"}};
};

template <>
struct Rule_names<RS::Merge_rule>
{
  static constexpr std::pair<RS::Merge_rule, const char*> table[] = {{RS::Merge_rule::branches, "branches"},
                                                                     {RS::Merge_rule::events, "events"}};
};

/// The names of `Enum`'s rules, the default first.
template <class Enum>
std::vector<std::string> rule_names()
{
  std::vector<std::string> names;
  for(const auto& entry : Rule_names<Enum>::table) names.push_back(entry.second);
  return names;
}

/// The name of `rule`.
template <class Enum>
const char* rule_name(Enum rule)
{
  for(const auto& entry : Rule_names<Enum>::table)
    if(entry.first == rule) return entry.second;
  throw std::logic_error("a rule without a name");
}

/// The rule named `name`; `std::invalid_argument` naming the choices when
/// there is none.
template <class Enum>
Enum rule_from_name(const std::string& name)
{
  std::string list;
  for(const auto& entry : Rule_names<Enum>::table) {
    if(name == entry.second) return entry.first;
    list += (list.empty() ? "" : ", ") + std::string(entry.second);
  }
  throw std::invalid_argument("expects one of " + list + ", got '" + name + "'");
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_RULE_NAMES_H
