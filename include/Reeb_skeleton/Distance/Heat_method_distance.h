// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_DISTANCE_HEAT_METHOD_DISTANCE_H
#define REEB_SKELETON_DISTANCE_HEAT_METHOD_DISTANCE_H

#include <Reeb_skeleton/internal/Component_meshes.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cfloat>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonDistance
/// Model of `VertexDistancePolicy`: approximate geodesic distances by the heat
/// method of Crane, Weischedel and Wardetzky, through CGAL's
/// `Heat_method_3::Surface_mesh_geodesic_distances_3`.
///
/// The constructor copies every connected component of the mesh and factors
/// its two sparse systems once: one solver per component, because CGAL's
/// solver, run on the whole mesh, uses one time step for all components,
/// returns `DBL_MAX` on a component without a source and mixes the
/// potentials of different components when several hold sources.  A query
/// solves two triangular systems per source (see `max_separate_sources`) in
/// each component that holds one; components without a source get +infinity.
/// The value at a source is exactly 0; negative values are clamped to 0.
/// `radius` is accepted for the concept and ignored (values are exact beyond it).
///
/// Several sources: CGAL 5.5 diffuses from all of them at once and takes, at
/// each vertex, the smallest |phi(v) - phi(s)| over the sources; its error
/// grows with the number of sources (on a unit icosphere of 2562 vertices, the
/// largest error relative to the largest distance is 0.7% for 1 random
/// source, 2.7% for 2, 9% for 10).  So by default a component holding at most
/// `max_separate_sources` sources gets the minimum of one solve per source
/// (1.0% for 2 sources, 1.6% for 10), which also makes a multi-source query
/// the minimum of its single-source queries.
///
/// Heat underflow (CGAL 5.5.1): with its fixed time step (mean edge length
/// squared) the heat decays by a factor of about e per mean edge length, so
/// 700 to 750 mean edge lengths from every source it underflows to 0, the
/// normalised gradient becomes 0/0 and every value of the component comes
/// back `DBL_MAX` (a sphere of about 1M vertices, a thin tube of 7k).  Rescaling does not help (the time step scales with the
/// mesh).  A query that gets a non-finite or `DBL_MAX` value on a component
/// replaces that component's values by edge Dijkstra distances, counts it
/// (`number_of_fallbacks()`), and calls the `warning_callback` once.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, triangulated
/// \tparam Mode `CGAL::Heat_method_3::Intrinsic_Delaunay` (default: much more
///         accurate on some meshes with obtuse triangles, about as accurate
///         elsewhere, 10-30% more set-up time; see doc/distance_policies.md)
///         or `CGAL::Heat_method_3::Direct`
///
/// Named parameters of the constructor:
/// - `vertex_point_map` (default: the internal point map of `tm`);
/// - `max_separate_sources`: a component holding at most this many sources
///   gets one solve per source, more get one joint solve (default 32; 0 means
///   always joint, the fastest);
/// - `warning_callback`: a `std::function<void(const std::string&)>` called
///   once, on the first fallback to edge Dijkstra (default: none).
///
/// The object keeps a pointer to `tm`, which must outlive it and stay
/// unchanged.  Copies share the solvers; queries are serialised by a mutex.
template <class TriangleMesh, class Mode = CGAL::Heat_method_3::Intrinsic_Delaunay>
class Heat_method_distance
{
  static_assert(std::is_same<Mode, CGAL::Heat_method_3::Direct>::value ||
                  std::is_same<Mode, CGAL::Heat_method_3::Intrinsic_Delaunay>::value,
                "Mode must be CGAL::Heat_method_3::Direct or Intrinsic_Delaunay");

  typedef internal::Component_surface_mesh Component_surface_mesh;
  typedef CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Component_surface_mesh, Mode> Solver;


public:
  typedef std::function<void(const std::string&)> Warning_callback;

  /// Copies the components of `tm` and factors their heat-method systems.
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Heat_method_distance(const TriangleMesh& tm,
                                const NamedParameters& np = parameters::default_values())
    : state_(std::make_shared<State>())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    state_->warn = choose_parameter(get_parameter(np, internal_np::warning_callback),
                                    Warning_callback());
    state_->max_separate = choose_parameter(get_parameter(np, internal_np::max_separate_sources),
                                            std::size_t(32));
    state_->parts = internal::make_component_meshes(tm, vpm, CGAL::get_initialized_vertex_index_map(tm));
    const std::size_t nc = state_->parts.components.size();
    state_->solvers.resize(nc);
    state_->fallback_arrays.resize(nc);
    for(std::size_t c = 0; c < nc; ++c)
      if(num_faces(state_->parts.components[c].mesh) != 0)
        state_->solvers[c].reset(new Solver(state_->parts.components[c].mesh));
  }

  /// `VertexDistancePolicy` (indices of the default vertex index map).
  void operator()(const std::vector<Index>& sources, std::vector<double>& d,
                 double radius = internal::infinity()) const
  {
    (void)radius; // a heat solve covers the whole component anyway
    State& st = *state_;
    const internal::Component_meshes& parts = st.parts;
    d.assign(parts.number_of_vertices(), internal::infinity());
    std::string warning;
    {
      std::lock_guard<std::mutex> lock(st.mutex);
      for(const auto& cs : internal::group_by_component(parts, sources)) {
        const internal::Component_mesh& c = parts.components[cs.first];
        std::vector<double> local(c.global.size(), 0.);
        if(st.solvers[cs.first] && !solve(st, cs.first, cs.second, local) && st.fallbacks++ == 0)
          warning = "Heat_method_distance: CGAL's heat method returned non-finite distances on a "
                    "connected component of " + std::to_string(c.global.size()) +
                    " vertices (heat underflow on a fine mesh); edge Dijkstra distances are "
                    "used there instead";
        for(std::size_t s : cs.second) local[s] = 0.;
        // The copies are normalised (Component_meshes::scale): back to the input's unit.
        for(std::size_t i = 0; i < local.size(); ++i) d[c.global[i]] = local[i] / parts.scale;
      }
    }
    // Outside the lock: the callback may query this policy.
    if(!warning.empty() && st.warn) st.warn(warning);
  }

  /// Number of component solves whose heat-method values were unusable and
  /// were replaced by edge Dijkstra distances, over all queries so far.
  std::size_t number_of_fallbacks() const
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->fallbacks;
  }

  /// Whether some query so far fell back to edge Dijkstra.
  bool has_fallen_back() const { return number_of_fallbacks() != 0; }

  /// Number of connected components (an isolated vertex is one).
  std::size_t number_of_connected_components() const { return state_->parts.components.size(); }

private:
  struct Local_distance_map
  {
    typedef Component_surface_mesh::Vertex_index key_type;
    typedef double value_type;
    typedef double reference;
    typedef boost::writable_property_map_tag category;
    std::vector<double>* d;
    friend void put(const Local_distance_map& m, key_type v, double x) { (*m.d)[std::size_t(v)] = x; }
  };

  struct State
  {
    internal::Component_meshes parts;
    std::vector<std::unique_ptr<Solver> > solvers; // null for a component without faces
    std::vector<std::unique_ptr<const Mesh_arrays> > fallback_arrays; // built on demand
    Warning_callback warn;
    std::size_t max_separate = 32;
    std::size_t fallbacks = 0;
    std::mutex mutex;
  };

  // One heat solve from `sources`; false if CGAL's values are unusable.
  static bool heat_solve(Solver& solver, const std::vector<std::size_t>& sources,
                         std::vector<double>& local)
  {
    typedef Component_surface_mesh::Vertex_index SM_vertex;
    solver.clear_sources();
    for(std::size_t s : sources) solver.add_source(SM_vertex(Component_surface_mesh::size_type(s)));
    solver.estimate_geodesic_distances(Local_distance_map{&local});
    // CGAL maps NaN to DBL_MAX; `!(x < DBL_MAX)` also catches NaN and inf.
    return std::all_of(local.begin(), local.end(), [](double x) { return x < DBL_MAX; });
  }

  // Heat distances from `sources` on component `ci`; false if they were
  // unusable and replaced by edge Dijkstra distances.
  static bool solve(State& st, std::size_t ci, const std::vector<std::size_t>& sources,
                    std::vector<double>& local)
  {
    Solver& solver = *st.solvers[ci];
    bool usable = true;
    if(sources.size() <= st.max_separate) {
      std::vector<double> single(local.size());
      std::fill(local.begin(), local.end(), internal::infinity());
      for(std::size_t s : sources) {
        if(!(usable = heat_solve(solver, {s}, single))) break;
        for(std::size_t i = 0; i < local.size(); ++i) local[i] = (std::min)(local[i], single[i]);
      }
    } else {
      usable = heat_solve(solver, sources, local);
    }
    if(usable) {
      for(double& x : local) x = (std::max)(x, 0.);
      return true;
    }
    const Component_surface_mesh& mesh = st.parts.components[ci].mesh;
    if(!st.fallback_arrays[ci])
      st.fallback_arrays[ci].reset(new Mesh_arrays(make_mesh_arrays(mesh)));
    std::vector<Index> s(sources.begin(), sources.end());
    const Mesh_arrays& fallback = *st.fallback_arrays[ci];
    internal::edge_dijkstra(fallback, s, local);
    // In the copy's unit, as the heat values would have been.
    for(double& x : local) x /= fallback.scale;
    return false;
  }

  std::shared_ptr<State> state_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_DISTANCE_HEAT_METHOD_DISTANCE_H
