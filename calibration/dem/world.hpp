// The 2D discrete-element engine: disks in the x-z plane with the mass and inertia of spheres,
// linear spring-dashpot contacts with regularised Coulomb friction and capillary bridges
// (contact.hpp), velocity Verlet, and a half neighbour list with a skin built from a cell grid.
// Dimensionless units (PHYSICS.md): d = 1, m = 1 for a grain of diameter 1, g = 1.
//
// The engine knows nothing of splash, files or command lines: protocols drive it. A World is
// single-threaded; run independent Worlds on separate threads.
#ifndef DEM_WORLD_HPP
#define DEM_WORLD_HPP

#include "error.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dem {

/// One grain as given to or read from a World.
struct Grain {
  double x = 0.0;  ///< centre, horizontal
  double z = 0.0;  ///< centre, vertical (up)
  double vx = 0.0;
  double vz = 0.0;
  double w = 0.0;  ///< angular velocity about the y axis, counter-clockwise in the (x, z) plane
  double diameter = 1.0;
  bool fixed = false;  ///< a wall grain: never moves, infinite mass
};

/// Everything that sets the physics and the numerics of a World.
struct Parameters {
  double k_n = 2e5;           ///< normal stiffness, m g / d (Table I: 2e5 to 2e7)
  double e_n = 0.88;          ///< normal restitution of a binary collision, (0, 1]
  double mu = 0.5;            ///< Coulomb friction coefficient, >= 0
  double gamma_t_ratio = 1.0; ///< gamma_t / gamma_n (Table I: 1)
  double dt = 1e-4;           ///< time step, sqrt(d/g); must be <= t_c / 20
  double gravity = 1.0;       ///< along -z, g
  double density = 1.909859317102744;  ///< 6/pi: a grain of diameter 1 has mass 1 (m = density pi d^3 / 6)
  double surface_tension = 0.0;  ///< Gamma, m g / d; a bridge pulls with at most pi d* Gamma (Eq. 4)
  double bridge_volume = 0.0;    ///< V_l, d^3; the bridge breaks at a gap of V_l^(1/3) (Eq. 5)
  double skin = 0.3;             ///< neighbour-list skin, d (0.3: quiescent beds and fast impacts both cheap, docs/performance.md)
  double max_overlap = 0.25;     ///< stop if an overlap exceeds this fraction of the smaller diameter
};

/// Binary contact duration scale t_c = pi sqrt(m_min / (2 k_n)) (PHYSICS.md) for the lightest grain.
double contact_time(double k_n, double lightest_mass);

class World {
 public:
  /// Validates the parameters (throws Error naming the first bad one, including dt > t_c / 20).
  World(const Parameters& parameters, const std::vector<Grain>& grains);

  /// Advances by one step (velocity Verlet). Throws Error, naming the step, the grains and the values,
  /// on a non-finite state or an overlap beyond the bound; the World is then not to be used further.
  void step();
  /// Advances by n steps.
  void run(std::int64_t n);

  /// Adds a grain (e.g. an impactor); returns its index. Indices of existing grains do not change.
  std::size_t add_grain(const Grain& grain);
  /// Sets a grain's velocity (translation and rotation).
  void set_velocity(std::size_t i, double vx, double vz, double w);
  /// Holds grain i (an index below size(), unchecked as for set_velocity) where it is from now on: it
  /// stops and becomes a wall (infinite mass, no gravity) that grains still touch; pairs of two held
  /// grains leave the neighbour list at the next step. It cannot be released.
  void hold(std::size_t i);
  /// Whether a mobile grain's contact with a held grain absorbs (a dashpot of sqrt(k_n m), the
  /// impedance of a chain of such grains, instead of the pair's own: what arrives at the held layer
  /// is damped out instead of reflected) or keeps the pair's dashpot (false, the default: a held
  /// grain is then a rigid wall). Walls given as fixed grains keep their dashpots either way.
  void set_held_contacts_absorb(bool absorb);

  /// Capillary cohesion: bridges pull with pi d* Gamma (Eqs. 3-5). With bridges forming enabled, a
  /// bridge forms at every contact (at once for every current contact: the paper's cohesion
  /// activation) and lives until its gap exceeds the rupture distance; it forms again only at a new contact.
  void set_capillary(double surface_tension, double bridge_volume);
  void set_bridges_forming(bool forming);
  /// Marks these pairs (i < j) as holding a bridge, as when loading a saved packing. Throws Error for a
  /// pair farther apart than the rupture distance.
  void restore_bridges(const std::vector<std::pair<std::size_t, std::size_t>>& pairs);

  std::size_t size() const noexcept { return x_.size(); }
  Grain grain(std::size_t i) const;
  std::vector<Grain> grains() const;
  const Parameters& parameters() const noexcept { return params_; }
  double mass(std::size_t i) const noexcept { return mass_[i]; }
  /// Contact and capillary force on grain i at the current positions (gravity excluded), m g.
  std::pair<double, double> force(std::size_t i) const { return {fx_[i], fz_[i]}; }
  std::int64_t step_count() const noexcept { return steps_; }
  double time() const noexcept { return static_cast<double>(steps_) * params_.dt; }

  /// Translational plus rotational kinetic energy of the mobile grains, m g d.
  double kinetic_energy() const;
  /// Gravitational (m g z) plus elastic (k_n h^2 / 2 per contact) potential energy, m g d.
  double potential_energy() const;
  /// Pairs (i < j) in contact (overlap > 0).
  std::vector<std::pair<std::size_t, std::size_t>> contacts() const;
  /// Pairs (i < j) holding a capillary bridge.
  std::vector<std::pair<std::size_t, std::size_t>> bridges() const;
  /// Number of neighbour-list rebuilds so far (for diagnostics and benchmarks).
  std::int64_t rebuild_count() const noexcept { return rebuilds_; }

 private:
  /// The constants of a pair, computed at a rebuild.
  struct PairConstants {
    std::int32_t j;
    double sum_r;          ///< r_i + r_j
    double gamma_n;        ///< dashpot of this pair
    double f_max;          ///< pi d* Gamma
    double d_star;         ///< 2 d_i d_j / (d_i + d_j)
    double overlap_limit;  ///< max_overlap * min(d_i, d_j)
  };
  /// Half neighbour list, structure of arrays (the geometry pass vectorises over it,
  /// pair_geometry.hpp): an entry per pair i < j within the cut-off at the last rebuild, sorted by i
  /// then j; row i is entries [start[i], start[i+1]). bonded is the bridge state; nx, nz, overlap and
  /// in_reach the geometry pass's outputs.
  struct NeighbourList {
    std::vector<std::int32_t> start, i, j;
    std::vector<std::uint8_t> bonded, in_reach;
    std::vector<double> sum_r, gamma_n, f_max, d_star, overlap_limit;
    std::vector<double> nx, nz, overlap;
    std::size_t size() const noexcept { return j.size(); }
    void clear();
    void append(std::int32_t row, const PairConstants& pair, std::uint8_t bond);
  };

  void validate() const;
  /// Each grain's allowance (how far it may move before the list is rebuilt) and its square: half
  /// the skin, or for a fast grain the flight of fast_grain_lookahead_steps at its speed (at most
  /// max_allowance), so that one fast grain does not rebuild the whole bed's list every few steps. A
  /// pair beyond r_i + r_j (+ the rupture distance) + a_i + a_j when the list is built cannot interact
  /// before one of the two has moved beyond its own allowance: the forces are those of a list with
  /// the uniform skin, to the bit.
  void assign_allowances();
  void rebuild();
  void compute_forces();
  /// Velocity Verlet half step: v += dt/2 (F/m - g), w += dt/2 T/I.
  void half_kick();
  void check_state() const;
  double cutoff_extra() const;
  /// Pairs (i < j) of the neighbour list whose entry k satisfies keep(k).
  template <typename Predicate>
  std::vector<std::pair<std::size_t, std::size_t>> pairs_where(Predicate keep) const;

  Parameters params_;
  double zeta_ = 0.0;
  double rupture_ = 0.0;
  bool bridges_forming_ = false;
  bool held_absorb_ = false;
  std::vector<std::uint8_t> held_;  ///< 1 for a grain held by hold()
  std::int64_t steps_ = 0;
  std::int64_t rebuilds_ = 0;
  bool rebuild_needed_ = true;

  // Grain state, structure of arrays.
  std::vector<double> x_, z_, vx_, vz_, w_, fx_, fz_, tq_;
  std::vector<double> radius_, mass_, inv_mass_, inv_inertia_;
  std::vector<double> gravity_;  ///< g, or 0 for a wall
  std::vector<double> x_built_, z_built_;  ///< positions at the last rebuild
  std::vector<double> allowance_, trigger_;  ///< d, and its square (assign_allowances)
  std::vector<std::size_t> fast_;            ///< grains with more than half the skin
  static constexpr std::int64_t fast_grain_lookahead_steps = 300;
  static constexpr double max_allowance = 2.0;         ///< d
  static constexpr std::size_t max_fast_grains = 64;   ///< beyond: none (each costs a pass over the bed)

  NeighbourList list_, old_list_;
  std::vector<PairConstants> row_;  ///< one row's pairs while a rebuild sorts them
  // Cell grid scratch, reused across rebuilds.
  std::vector<std::int32_t> cell_of_, cell_start_, cell_cursor_, cell_items_;
};

}  // namespace dem

#endif
