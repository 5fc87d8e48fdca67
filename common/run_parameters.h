#pragma once
/**
 * @file run_parameters.h
 * Plain parameter structs for a tsunamix run. They are filled from the .prm
 * file by app/parameters.cc (deal.II ParameterHandler) and read by the
 * solvers, which therefore never see deal.II headers. Units are SI.
 */
#include <limits>
#include <string>
#include <vector>

#include "common/analytic.h"

namespace tsunamix
{
  /// Dam break/Channel end: what closes the channel at x = Channel length.
  enum class ChannelEnd
  {
    open,   ///< free overfall: water leaves and is counted as outflow
    wall,   ///< closed tank
    outflow ///< non-reflecting open boundary (SPH outlet buffer, SWE outflow boundary)
  };

  /// Dam break/Reservoir end: what closes the reservoir at x = -L.
  enum class ReservoirEnd
  {
    wall,  ///< closed reservoir
    inflow ///< an inlet driven by subsection Inflow
  };

  /// Mode: which solvers run.
  enum class Mode
  {
    sph,    ///< particles only
    swe,    ///< shallow water only
    coupled ///< the SWE over the reservoir and far field, the SPH downstream
  };

  /// The name of @p m in the parameter file and in summary.json.
  inline const char *mode_name(const Mode m)
  {
    return m == Mode::sph ? "sph" : m == Mode::swe ? "swe" : "coupled";
  }

  /// Coupling/Inlet condition: what the SPH inlet takes from the SWE state at x_i.
  enum class InletCondition
  {
    state,         ///< the SWE's depth and discharge both
    discharge,     ///< q = h u; the depth follows from the SPH's outgoing invariant
    characteristic ///< the incoming invariant u + 2 sqrt(g h) only
  };

  /// Geometry (top level): what shapes the domain and the bed.
  enum class Geometry
  {
    dam_break,  ///< the reservoir and channel of subsection Dam break (flat bed)
    bathymetry  ///< the extent and bed of Bathymetry/File, the sea of subsection Waves
  };

  /// Bathymetry (../shared/CONTRACT.md §5): the bed from a file.
  struct BathymetryParameters
  {
    /// absolute path (resolved against the case file). 1D SWE: CSV x,z
    /// (m, z up), x strictly increasing; the domain is its extent
    std::string file;
    /// Not a parameter: coupled mode gives each solver its part of the
    /// extent, the SWE [x_first, x_end = x_R] (its end the interface
    /// boundary), the SPH [x_begin = x_i, x_last] (an inlet at x_i);
    /// infinite = the file's own end
    double x_begin = -std::numeric_limits<double>::infinity();
    double x_end   = std::numeric_limits<double>::infinity();
  };

  /// Waves/Type.
  enum class WaveType
  {
    none,             ///< the sea at rest at the still water level
    solitary,         ///< a solitary wave as the initial state
    surface_elevation ///< eta(t) imposed at the seaward boundary (x minimum)
  };

  /// Waves (../shared/CONTRACT.md §5): the sea and what comes in from it.
  struct WaveParameters
  {
    WaveType    type              = WaveType::none;
    double      still_water_level = 0.0;  ///< m, z of the sea at rest (water where z_bed < level)
    double      height            = 0.01; ///< m, H of the solitary wave above the level
    double      crest_position    = 10.0; ///< m, x of the crest at t = 0 (it travels to +x)
    std::string file;                     ///< CSV t,eta (absolute path), Type = surface elevation
    /// m: a node is wet for the run-up (runup.csv) where its depth exceeds this
    double      runup_depth       = 1e-4;
  };

  /// Geometry and initial state of the dam break (docs/user_guide.md, Parameters).
  struct DamBreakParameters
  {
    double reservoir_length  = 50.0; ///< L, m: reservoir occupies -L <= x <= 0
    double impoundment_depth = 0.40; ///< d0, m
    double still_water_depth = 0.0;  ///< h0, m, over 0 < x <= channel length
    double channel_length    = 14.0; ///< m
    double channel_width     = 1.4;  ///< m (3D SPH, 2D SWE)
    bool   open_end          = true; ///< channel end: open or outflow (water leaves) or wall
    ChannelEnd  channel_end   = ChannelEnd::open;
    ReservoirEnd reservoir_end = ReservoirEnd::wall; ///< x = -L: wall or an inlet (InflowParameters)
  };

  /// The periodic uniform open channel (SPH only, subsection "Periodic
  /// channel"): replaces the dam-break geometry by a layer of depth h over a
  /// floor of length L, periodic in x with period [0, L), no end walls
  /// (docs/user_guide.md). The width is Dam break/Channel width (3D).
  struct PeriodicChannelParameters
  {
    bool   enabled          = false;
    double length           = 1.0; ///< L, m: the period (a whole number of particle spacings)
    double depth            = 0.1; ///< h, m
    double initial_velocity = 0.0; ///< m/s, uniform along x at t = 0
  };

  /// The upstream inlet (docs/user_guide.md, Open boundaries), SPH and SWE alike.
  struct InflowParameters
  {
    std::string type = "state"; ///< state: impose depth and velocity | discharge: impose q
    double      depth     = 0.2; ///< m
    double      velocity  = 0.0; ///< m/s, depth mean, into the domain
    double      discharge = 0.0; ///< m^2/s per unit width (type discharge)
    std::string hydrograph_file; ///< CSV t + any of depth, velocity, discharge (absolute path)
    std::string velocity_profile = "uniform"; ///< uniform | power-1/7 | log-law
  };

  /// The downstream open boundary (Dam break/Channel end = outflow).
  struct OutflowParameters
  {
    /// Reference (tailwater) state whose incoming Riemann invariant
    /// U - 2 sqrt(g h) a subcritical outlet imposes; depth < 0: the still water depth h0.
    double reference_depth    = -1.0; ///< m
    double reference_velocity = 0.0;  ///< m/s
  };

  /// SPH/Wall condition: the wall particles' ghost velocity and the wall stress.
  enum class WallCondition
  {
    no_slip,   ///< mirrored ghost velocity (Adami et al. 2012); the viscous term gives the stress
    free_slip, ///< ghost velocity = the fluid's Shepard mean: no wall stress
    log_law    ///< free-slip ghost velocity + the equilibrium wall-law stress (sph/wall_law.h)
  };

  /// SPH/Particle shifting (sph/shifting.h; docs/theory.md, "Particle shifting").
  enum class ParticleShifting
  {
    none,      ///< Lagrangian particles
    delta_plus ///< delta-plus-SPH shifting with the free-surface treatment (Sun et al. 2017)
  };

  enum class TimeIntegrator
  {
    symplectic_euler, ///< the seed paper's scheme: kick, then drift
    verlet,           ///< kick-drift-kick leapfrog, second order, one force evaluation
    /// dual time stepping: the leapfrog on acoustic steps for pressure and
    /// density; viscous, eddy-viscosity and wall-law terms on advection steps
    /// and held between them (docs/theory.md, "Dual time stepping")
    dual
  };

  /// SPH model (docs/user_guide.md, Parameters); defaults are the seed's Table 1.
  struct SphParameters
  {
    double particle_spacing       = 0.005; ///< dx, m
    double smoothing_length_ratio = 2.1;   ///< l / dx
    double speed_of_sound         = 125.0; ///< c0, m/s
    double reference_density      = 1000.0; ///< rho0, kg/m^3; also the SWE's (RunParameters::density())
    double kinematic_viscosity    = 1e-6;  ///< nu^K, m^2/s
    double smagorinsky_constant   = 0.17;  ///< Cs, eq. (6)
    double gamma                  = 7.0;   ///< Tait exponent, eq. (5)
    /// g, m/s^2: the run's gravity, also the SWE's (RunParameters::gravity())
    double gravity                = analytic::default_gravity;
    /// S = tan(theta): gravity is g (sin theta, -cos theta) in the bed's frame
    /// (x along the bed, the last coordinate normal to it), sph/gravity.h
    double bed_slope              = 0.0;
    bool   density_diffusion      = true;  ///< delta-SPH (Fourtakas et al. 2019)
    double density_diffusion_delta = 0.1;  ///< delta
    /// a fluid particle with no fluid neighbour (spray) keeps rho >= rho0:
    /// no negative pressure, which pulls it into walls (docs/theory.md)
    bool   lone_particle_pressure_floor = true;
    TimeIntegrator integrator     = TimeIntegrator::verlet;
    ParticleShifting particle_shifting = ParticleShifting::none;
    double cfl_number             = 0.2;   ///< acoustic CFL: dt <= C l / (c0 + |v|max)
    double force_cfl_number       = 0.25;  ///< dt <= C sqrt(l / |a|max)
    double viscous_cfl_number     = 0.125; ///< dt <= C l^2 / nu_max
    /// dual: advection step <= C l / |v|max (and the viscous limit)
    double advection_cfl_number   = 0.25;
    double neighbour_skin_ratio   = 0.15;  ///< Verlet skin / (2 l)
    int    wall_layers            = 0;     ///< 0 = enough to cover the kernel support
    double wall_height_ratio      = 2.0;   ///< end/back wall height / d0
    WallCondition wall_condition  = WallCondition::no_slip;
    /// log-law: height above the wall where the tangential velocity is
    /// sampled (capped at l - dx/2 by the pair-list reach), m
    double wall_sampling_height   = 0.01;
    /// Smagorinsky filter width Delta / l (the seed: Delta = l)
    double smagorinsky_filter_ratio = 1.0;
    int    threads                = 0;     ///< 0 = OMP_NUM_THREADS or every core
    double imbalance_threshold    = 1.05;  ///< MPI: repartition when max/mean work passes this
    int    buffer_layers          = 0;     ///< open-boundary buffers; 0 = ceil((2 l + skin) / dx)
    double boundary_relaxation_time = 0.05; ///< s: low-pass time of the open-boundary state
    double equivalent_sand_roughness = 0.0; ///< k_s, m (log-law wall and inflow profile: k_s / 30)
    /// log-law: the outer layer's eddy viscosity from the log-wake mixing
    /// length (docs/theory.md, W6) besides Smagorinsky; false = Smagorinsky only
    bool   mixing_length_outer_layer = false;
    double wake_strength             = 0.2; ///< Coles' Pi of the log-wake law (W6)
  };

  /// Shallow-water solver (docs/swe.md).
  struct SweParameters
  {
    double cell_size             = 0.05; ///< m
    double darcy_friction_factor = 0.0;  ///< f; 0 = frictionless
    double cfl_number            = 0.9;  ///< tau = CFL tau_max (low-order IDP bound)
    double dry_depth             = 1e-6; ///< m: wet/dry cutoff
    int    polynomial_degree     = 1;
    bool   second_order          = true;
    std::string left_boundary    = "wall";
    std::string right_boundary   = "auto"; ///< auto: from Dam break/Channel end
    std::string inflow_hydrograph;         ///< "t0:Q0, t1:Q1, ..." m^3/s (per unit width in 1D)
    std::string mesh_file;                 ///< Gmsh file for 2D; empty = channel of width W
    std::string bathymetry = "flat";       ///< flat | bump
    // --- the SWE solver's (docs/swe.md) ---
    double bump_height     = 0.1;  ///< m, bump crest above the flat bed (Bathymetry = bump)
    double bump_center     = -1.0; ///< m, x of the crest
    double bump_half_width = 1.0;  ///< m: z = H max(0, 1 - ((x - xc)/w)^2)
    std::string initial_state = "dam break"; ///< dam break | lake at rest (level d0 everywhere)
    double state_depth     = 0.0;  ///< m, prescribed-state boundary depth
    double state_velocity  = 0.0;  ///< m/s, prescribed-state boundary velocity (x)
    double smoothness_power = 1.0; ///< p of the high-order viscosity indicator
    /// Set by the coupling only: the SWE domain is [-L, Channel length] and
    /// may end inside the reservoir (Channel length <= 0).
    bool coupled = false;
  };

  struct CouplingParameters
  {
    double interface_position = 8.0; ///< m: x_i, the SPH inlet plane (2D/1D and 3D/2D)
    double overlap_width      = 0.5; ///< m: the SWE ends at x_i + overlap width
    std::string overlap_polygon_file; ///< closed "x y" polygon (absolute path); empty = strip
    InletCondition inlet_condition = InletCondition::state; ///< what the SPH inlet imposes
    /// s: time constant of the first-order low-pass of the SPH's section state at
    /// x_R before it becomes the SWE's exterior state (0 = the step mean as it is)
    double exchange_filter_time = 0.0;
  };

  /// Coastal structures (docs/user_guide.md, Structures), SPH mode.
  struct StructureParameters
  {
    std::vector<std::string> files;   ///< absolute paths (resolved against the case file)
    std::vector<std::string> names;   ///< one per file (default: the file stems)
    /// per structure, the offset added to the file's coordinates: (x, z) in
    /// 2D, (x, y, z) in 3D, m; empty = no offsets
    std::vector<std::vector<double>> offsets;
    std::vector<std::string>         probe_names;  ///< Pressure probes
    std::vector<std::vector<double>> probe_points; ///< (x, z) or (x, y, z), m
    /// s: centred moving-average window of the filtered peaks in summary.json
    double peak_filter_window = 0.05;
    /// Design checks: the upstream station lies this far upstream of each
    /// structure's front face (m), and the drag coefficient of FEMA P-646's
    /// hydrodynamic force
    double design_station_distance = 0.5;
    double drag_coefficient        = 2.0;
    /// Output directory of a run of the same case without the structures
    /// (resolved against the case file), whose gauges at the front faces
    /// give the design checks' undisturbed flow; empty = the upstream
    /// station of this run
    std::string undisturbed_flow;
  };

  struct GaugeParameters
  {
    std::vector<std::string> names;
    std::vector<double>      positions;  ///< x, m from the dam
    double output_interval   = 0.01;     ///< s
    double arrival_threshold = 0.01;     ///< m above h0
    double velocity_interval = 0.1;      ///< s between velocity profiles (0 = none)
  };

  struct OutputParameters
  {
    std::string directory      = "out/default";
    double      field_interval = 0.5;  ///< s; 0 = none
    double      checkpoint_interval = 60.0; ///< s of wall time between checkpoints; 0 = none
  };

  struct RunParameters
  {
    Mode        mode      = Mode::sph;
    int         dimension = 2;
    double      end_time  = 10.0;  ///< s
    Geometry    geometry  = Geometry::dam_break;
    BathymetryParameters bathymetry;
    WaveParameters       waves;
    DamBreakParameters dam_break;
    PeriodicChannelParameters periodic_channel;
    InflowParameters   inflow;
    OutflowParameters  outflow;
    SphParameters      sph;
    SweParameters      swe;
    CouplingParameters coupling;
    StructureParameters structures;
    GaugeParameters    gauges;
    OutputParameters   output;
    std::string        case_file;     ///< the .prm path (for messages)
    std::string        effective_prm; ///< the full effective parameter set as text

    /// The run's gravity, m/s^2, and water density, kg/m^3: one value each,
    /// read by every solver of the run (SPH, SWE, their loads and design
    /// forces), so that coupled solvers cannot disagree. In the .prm they are
    /// SPH/Gravity and SPH/Reference density (docs/user_guide.md, Parameters) in every mode.
    double gravity() const { return sph.gravity; }
    double density() const { return sph.reference_density; }
  };
} // namespace tsunamix
