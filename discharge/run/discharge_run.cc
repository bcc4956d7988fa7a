// RunDischarge: the step loop of a discharge run, the ground bookkeeping and the run folder.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include "bond_model/io/run_output.h"
#include "bond_model/io/section_view.h"
#include "bond_model/step/run_loop.h"
#include "discharge/run/discharge_checkpoint.h"
#include "discharge/run/discharge_h5.h"
#include "discharge/run/discharge_plots.h"
#include "discharge/run/discharge_run.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/manifest.h"
#include "util/plot_export.h"

namespace bpm {
namespace {

double Finite(double v) { return std::isfinite(v) ? v : -1.0; }

// The box whose strict inside holds no sphere that TrackGround sorts out: below its floor a
// sphere may have landed (z - r <= ground_z + 0.02 r gives z <= ground_z + 1.02 r; 1.03 r_max
// leaves room for rounding), past its other faces it is a stray. With it, the engine lists after
// each step the spheres TrackGround must look at (Simulation::watched(), found by the threads of
// the force pass) and TrackGround reads no other position. False where the box is empty (a
// domain smaller than the ground margin): TrackGround then looks at every sphere.
double LargestRadius(const Simulation& sim) {
  double r_max = 0.0;
  for (double r : sim.particles().radius) r_max = std::max(r_max, r);
  return r_max;
}

bool WatchGround(const DischargeOptions& o, const DischargeScene& sc, Simulation& sim) {
  const double r_max = LargestRadius(sim);
  const Vec3 lo(-0.5 * o.discharger.ground_width, sc.outlet_y - o.discharger.ground_length,
                sc.ground_z + 1.03 * r_max);
  const Vec3 hi(0.5 * o.discharger.ground_width, 0.5, 1.0);
  if (!(lo.array() < hi.array()).all()) return false;
  sim.SetWatchBox(lo, hi);
  return true;
}

// Sorts every active sphere that reached the ground or left the domain: landings are recorded
// and laid on the ground (deactivated); strays are removed and counted. Looks at the spheres of
// `candidates` (ascending; null: all), which must hold every sphere that qualifies.
void TrackGround(const DischargeOptions& o, const DischargeScene& sc, Simulation& sim,
                 const std::vector<int>* candidates, std::vector<std::uint8_t>* state,
                 DischargeSummary* s) {
  const Particles& p = sim.particles();
  const double t = sim.time();
  const int n = candidates ? static_cast<int>(candidates->size()) : p.size();
  for (int k = 0; k < n; ++k) {
    const int i = candidates ? (*candidates)[k] : k;
    if (!p.active[i]) continue;
    const Vec3& x = p.x[i];
    const bool stray = x.z() < sc.ground_z || std::abs(x.x()) > 0.5 * o.discharger.ground_width ||
                       x.y() > 0.5 || x.y() < sc.outlet_y - o.discharger.ground_length ||
                       x.z() > 1.0 || !x.allFinite();
    if (stray) {
      (*state)[i] = kRemoved;
      s->removed_mass += p.mass[i];
      sim.Deactivate(i);
    } else if (x.z() - p.radius[i] <= sc.ground_z + 0.02 * p.radius[i]) {
      (*state)[i] = kLanded;
      const double coord = o.ground_speed * t - (sc.outlet_y - x.y());
      s->landings.push_back({t, coord, p.mass[i]});
      s->landed_mass += p.mass[i];
      sim.Deactivate(i);
    }
  }
}

DischargeCensus Census(const DischargeScene& sc, const std::vector<std::uint8_t>& state) {
  DischargeCensus c;
  const Particles& p = sc.sim->particles();
  for (int i = 0; i < p.size(); ++i) {
    if (state[i] == kLanded) ++c.landed;
    else if (state[i] == kRemoved) ++c.removed;
    else if (state[i] == kWaiting) ++c.waiting;
    else if (p.x[i].z() >= sc.outlet_z) ++c.in_discharger;
    else ++c.falling;
  }
  return c;
}

// The picture of the discharger now (section_view.h): out_dir/snapshots/t_<time>s.svg.
void WriteSnapshot(const DischargeOptions& o, const DischargeScene& sc, const DischargeSummary& s,
                   double spacing) {
  const Simulation& sim = *sc.sim;
  const std::string name = SnapshotFileName(sim.time(), spacing);
  char caption[256];
  std::snprintf(caption, sizeof caption,
                "discharge at t = %.3f s: %g r/min, %s section, %g deg; landed %.2f g, "
                "%d of %d bonds broken",
                sim.time(), o.speed_rpm, ToString(o.section).c_str(), o.rise_angle_deg,
                1e3 * s.landed_mass, static_cast<int>(sim.breakage_log().size()), s.bonds_formed);
  const std::filesystem::path dir = o.out_dir / "snapshots";
  std::filesystem::create_directories(dir);
  WriteTextAtomically(dir / name, SectionSnapshotSvg(sim, DischargerSectionViews(o.discharger, sc.ground_z), caption));
}

// breakage_map.svg: the section views at the end of the run with a dot where each
// bond broke, coloured by its region, and the count per region in the legend.
void WriteBreakageMap(const DischargeOptions& o, const DischargeScene& sc,
                      const DischargeSummary& s) {
  SectionOverlay overlay;
  const auto& log = sc.sim->breakage_log();
  for (std::size_t k = 0; k < log.size(); ++k)
    overlay.markers.push_back({log[k].position, RegionColor(s.breakage_regions[k])});
  for (BreakageRegion r : AllBreakageRegions()) {
    const int n = s.breakage_by_region[static_cast<int>(r)];
    if (n > 0)
      overlay.legend.emplace_back(RegionColor(r),
                                  std::string(RegionName(r)) + ": " + std::to_string(n) + " bonds");
  }
  char caption[200];
  std::snprintf(caption, sizeof caption,
                "where the bonds broke: %d of %d bonds, t = 0 to %.3f s (dots at the bonds' "
                "contact points, coloured by region)",
                s.bonds_broken, s.bonds_formed, sc.sim->time());
  WriteTextAtomically(o.out_dir / "breakage_map.svg",
                      SectionSnapshotSvg(*sc.sim, DischargerSectionViews(o.discharger, sc.ground_z),
                                         caption, overlay));
}

// The run folder's files besides RunWriter's, the per-bond breakage log with each bond's region
// among them (RunWriter's own log is switched off in discharge runs).
void WriteOutputs(const DischargeOptions& o, const DischargeSummary& s,
                  const std::vector<BreakageEvent>& breakage) {
  const auto& dir = o.out_dir;
  WriteTextAtomically(dir / "metrics.json", s.ToJson().dump(2) + "\n");
  std::ostringstream flow, broken, zones, land;
  flow << "time_s,landed_mass_kg,mass_flow_kg_per_s,wheel_torque_nm\n";
  broken << "time_s,broken_bonds,freed_mass_fraction\n";
  for (const DischargeSample& x : s.samples) {
    flow << x.time << ',' << x.landed_mass << ',' << x.mass_flow << ',' << x.wheel_torque << '\n';
    broken << x.time << ',' << x.broken_bonds << ',' << x.freed_mass_fraction << '\n';
  }
  zones << "zone,start_m,end_m,mass_kg\n";
  for (std::size_t k = 0; k < s.zone_masses.size(); ++k) {
    const double a = o.zones.start + k * o.zones.length;
    zones << k + 1 << ',' << a << ',' << a + o.zones.length << ',' << s.zone_masses[k] << '\n';
  }
  land << "time_s,ground_coordinate_m,mass_kg\n";
  for (const GroundLanding& g : s.landings) land << g.time << ',' << g.coordinate << ',' << g.mass << '\n';
  WriteTextAtomically(dir / "mass_flow.csv", flow.str());
  WriteTextAtomically(dir / "breakage_over_time.csv", broken.str());
  std::string log = BrokenBondsCsvHeader() + ",region\n";
  for (std::size_t k = 0; k < breakage.size(); ++k)
    log += BrokenBondsCsvRow(breakage[k]) + "," + RegionName(s.breakage_regions[k]) + "\n";
  WriteTextAtomically(dir / kBrokenBondsCsv, log);
  WriteTextAtomically(dir / "zone_masses.csv", zones.str());
  WriteTextAtomically(dir / "landings.csv", land.str());
  plot::SavePlotFiles(MassFlowFigure(s).ToSvg(), dir / "mass_flow.svg");  // and .png, .pdf
  plot::SavePlotFiles(ZoneMassFigure(s, o.zones).ToSvg(), dir / "zone_masses.svg");
}

// {"kick": [thread 0, thread 1, ...], "forces": [...], "gather": [...]}
nlohmann::json ThreadWorkJson(const std::vector<std::vector<double>>& work) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t p = 0; p < work.size(); ++p)
    j[ThreadSplit::PhaseName(static_cast<int>(p))] = work[p];
  return j;
}

}  // namespace

namespace {

double NanIfNot(bool ok, double v) { return ok ? v : NAN; }

nlohmann::json SteadyJson(const SteadyDischarge& d) {
  return {{"reached", d.reached},
          {"method", "MSER-5 on the landed mass flow (docs/discharge.md)"},
          {"start_s", NanIfNot(d.reached, d.start_time)},
          {"mass_flow_kg_per_s", NanIfNot(d.reached, d.mass_flow)},
          {"revolutions", NanIfNot(d.reached, d.revolutions)},
          {"zones_laid", d.zones_laid},
          {"zone_start_m", NanIfNot(d.zones_laid, d.zone_start)},
          {"zone_masses_kg", d.zone_masses},
          {"cv_percent", NanIfNot(d.zones_laid, d.cv_percent)},
          {"note", d.note}};
}

// The breakage at the times of the paper's Fig. 9 (3.15, 6.7 and 10 s), from the first sample at
// or after each; a time past the run is left out.
nlohmann::json AtPaperTimesJson(const std::vector<DischargeSample>& samples) {
  nlohmann::json j = nlohmann::json::array();
  for (double t : {3.15, 6.7, 10.0}) {
    for (const DischargeSample& x : samples) {
      if (x.time < t - 1e-9) continue;
      j.push_back({{"time_s", t}, {"sample_time_s", x.time}, {"bonds_broken", x.broken_bonds},
                   {"freed_mass_fraction", x.freed_mass_fraction},
                   {"landed_mass_kg", x.landed_mass}});
      break;
    }
  }
  return j;
}

nlohmann::json BreakageByRegionJson(const std::array<int, kBreakageRegions>& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (BreakageRegion r : AllBreakageRegions()) j[RegionName(r)] = counts[static_cast<int>(r)];
  return j;
}

}  // namespace

nlohmann::json BrushJson(const BrushSummary& b) {
  if (!b.compliant) return {{"compliant", false}};
  auto degrees = [](std::vector<double> v) {
    for (double& a : v) a *= 180.0 / std::numbers::pi;
    return v;
  };
  const std::vector<double> peak = degrees(b.peak_angle);
  return {{"compliant", true},
          {"segments", b.peak_angle.size()},
          {"segment_stiffness_n_m_per_rad", b.hinge.stiffness},
          {"segment_inertia_kg_m2", b.hinge.inertia},
          {"segment_damping_n_m_s_per_rad", b.hinge.damping},
          {"stop_deg", b.hinge.max_angle * 180.0 / std::numbers::pi},
          {"peak_angle_deg", peak},
          {"largest_peak_angle_deg", peak.empty() ? 0.0 : *std::max_element(peak.begin(), peak.end())},
          {"final_angle_deg", degrees(b.final_angle)}};
}

nlohmann::json DischargeSummary::ToJson() const {
  return {{"cv_percent", Finite(cv_percent)},
          {"cv_defined", std::isfinite(cv_percent)},
          {"y1_cv_percent", Finite(cv_percent)},
          {"y2_broken_bond_fraction", broken_bond_fraction},
          {"broken_bond_fraction", broken_bond_fraction},
          {"freed_mass_fraction", freed_mass_fraction},
          {"eq9_literal_unfreed_fraction", 1.0 - freed_mass_fraction},
          {"bonds_formed", bonds_formed},
          {"bonds_broken", bonds_broken},
          {"spheres", spheres},
          {"block_mass_kg", block_mass},
          {"fill_mass_kg", fill_mass},
          {"fill_granules", fill_granules},
          {"fed_mass_kg", fed_mass},
          {"landed_fraction", fed_mass > 0.0 ? landed_mass / fed_mass : 0.0},
          {"discharged_mass_kg", landed_mass},
          {"removed_mass_kg", removed_mass},
          {"zone_masses_kg", zone_masses},
          {"revolutions", revolutions},
          {"mass_per_revolution_kg", mass_per_revolution},
          {"eq3_mass_per_revolution_kg", eq3_mass_per_revolution},
          {"steady_mass_per_revolution_kg", NanIfNot(steady.reached, steady.mass_per_revolution)},
          {"steady_state", SteadyJson(steady)},
          {"at_paper_times", AtPaperTimesJson(samples)},
          {"mean_wheel_torque_nm", mean_wheel_torque},
          {"census", {{"waiting", census.waiting},
                      {"in_discharger", census.in_discharger}, {"falling", census.falling},
                      {"landed", census.landed}, {"removed", census.removed}}},
          {"steps", steps},
          {"dt_s", dt},
          {"time_step", {{"rayleigh_s", time_step.rayleigh},
                         {"hertz_s", time_step.hertz < 1e299 ? time_step.hertz : NAN},
                         {"bond_limit_s", time_step.bond < 1e299 ? time_step.bond : NAN},
                         {"reference_speed_m_per_s", time_step.reference_speed},
                         {"bond_network_s", time_step.bond_network < 1e299 ? time_step.bond_network : NAN},
                         {"recommended_s", time_step.recommended},
                         {"dt_over_recommended", time_step.recommended > 0 ? dt / time_step.recommended : NAN}}},
          {"breakage_by_region", BreakageByRegionJson(breakage_by_region)},
          {"brush", BrushJson(brush)},
          {"warnings", warnings},
          {"wall_seconds", wall_seconds},
          // Where the wall time went (wall-clock figures: they differ from run to run).
          {"timing",
           {{"thread_work_seconds", ThreadWorkJson(thread_work_seconds)},
            {"neighbor_builds", neighbor_builds},
            {"neighbor_build_seconds", neighbor_build_seconds}}}};
}

std::string DischargeSummary::BriefReport() const {
  std::ostringstream s;
  s << "discharge: " << spheres << " spheres, " << bonds_formed << " bonds; landed "
    << 1e3 * landed_mass << " g of " << 1e3 * fed_mass << " g fed (blocks " << 1e3 * block_mass
    << " g, fill " << 1e3 * fill_mass << " g); CV " << cv_percent
    << " %; broken bonds " << 100.0 * broken_bond_fraction << " %; freed mass "
    << 100.0 * freed_mass_fraction << " %; " << 1e3 * mass_per_revolution
    << " g/rev (Eq. 3: " << 1e3 * eq3_mass_per_revolution << " g/rev"
    << (steady.reached ? "; steady " + std::to_string(1e3 * steady.mass_per_revolution) + " g/rev"
                       : std::string())
    << "); torque "
    << mean_wheel_torque << " N m; " << steps << " steps in " << wall_seconds << " s\n";
  return s.str();
}

std::string SnapshotFileName(double t, double spacing) {
  // Snapshot k is taken at the first step with t >= k spacing (within half a step), so with a
  // spacing of at least 10^-d the times rounded to d decimals differ (two reals a grid step or
  // more apart never round to the same grid point).
  int decimals = 3;
  while (decimals < 9 && spacing * (1.0 + 1e-9) < std::pow(10.0, -decimals)) ++decimals;
  char name[64];
  std::snprintf(name, sizeof name, "t_%.*fs.svg", decimals, t);
  return name;
}

namespace {

// The time-step limits of the scene at the fastest speed it starts with (the drop speed; the
// wheel's rim moves slower: 0.07 m/s at 21 r/min), docs/physics.md §4, and a warning when dt
// exceeds them.
void CheckTimeStep(const DischargeOptions& o, const Simulation& sim, DischargeSummary* s) {
  s->dt = o.dt;
  s->time_step = sim.TimeStepLimits(std::max(o.block_drop_speed, 0.1));
  if (o.log) o.log("time step: " + s->time_step.Report(o.dt));
  if (o.dt <= s->time_step.recommended) return;
  std::ostringstream w;
  w << "dt = " << o.dt << " s exceeds the recommended " << s->time_step.recommended
    << " s (min of 0.2 T_R, T_H/10 and the bond spring time sqrt(m/k)); the explicit "
       "integration may be inaccurate or blow up (the run stops at once if it does)";
  s->warnings.push_back(w.str());
  if (o.log) o.log("warning: " + w.str());
}

// The manifest of a discharge run: its inputs and the settings a reader looks for first.
Manifest DischargeManifest(const DischargeOptions& o) {
  Manifest m;
  m.command_line = o.command_line;
  m.AddInput(o.block_file);
  if (!o.bonds_file.empty()) m.AddInput(o.bonds_file);
  m.seed = o.seed;
  m.threads = o.threads;
  m.dt = o.dt;
  m.parameters = {{"speed_rpm", o.speed_rpm}, {"section", ToString(o.section)},
                  {"rise_angle_deg", o.rise_angle_deg}, {"blocks", o.blocks},
                  {"duration_s", o.duration}, {"ground_speed_m_per_s", o.ground_speed},
                  {"zones", o.zones.count}, {"zone_length_m", o.zones.length},
                  {"zone_start_m", o.zones.start},
                  {"block_drop_speed_m_per_s", o.block_drop_speed},
                  {"fill_mass_g", 1e3 * o.feed.fill_mass},
                  {"fill_time_s", o.feed.fill_time},
                  {"block_time_s", o.feed.block_time},
                  {"blocks_at_start", o.feed.blocks_at_start}, {"grooves", o.wheel.grooves},
                  {"groove_depth_m", o.wheel.groove_depth},
                  {"groove_width_m", o.wheel.groove_width},
                  {"scoop_steep_run_m", o.wheel.scoop_steep_run},
                  {"throat_width_m", o.discharger.throat_width},
                  {"brush_gap_m", o.discharger.brush_gap}};
  return m;
}

// The frames writer (run.h5 / run.xdmf), when the run writes frames into a folder.
std::unique_ptr<RunWriter> MakeFrameWriter(const DischargeOptions& o) {
  if (o.out_dir.empty()) return nullptr;
  std::filesystem::create_directories(o.out_dir);
  if (!o.write_frames) return nullptr;
  RunWriterOptions wo;
  wo.out_dir = o.out_dir;
  wo.command = "discharge";
  wo.output_interval = o.output_interval;
  wo.particles_csv = false;
  wo.broken_bonds_csv = false;  // the discharge writes its own, with each bond's region
  return std::make_unique<RunWriter>(wo);
}

// Section views at t = k duration / snapshots: snapshot k at the first step with t >= its time
// (k = 0 before the first step). On resume the count follows from the time, so it needs no
// checkpoint entry.
class SnapshotSchedule {
 public:
  explicit SnapshotSchedule(const DischargeOptions& o)
      : o_(o), on_(o.snapshots > 0 && !o.out_dir.empty()),
        every_(on_ ? o.duration / o.snapshots : 0.0) {}
  void Start(const DischargeScene& sc, const DischargeSummary& s, bool resumed) {
    if (!on_) return;
    if (resumed) {
      done_ = Index(sc.sim->time());
      return;
    }
    WriteSnapshot(o_, sc, s, every_);
    done_ = 0;
  }
  void AfterStep(const DischargeScene& sc, const DischargeSummary& s) {
    if (!on_) return;
    const long long k = Index(sc.sim->time());
    if (k <= done_ || k > o_.snapshots) return;
    WriteSnapshot(o_, sc, s, every_);
    done_ = k;
  }

 private:
  long long Index(double t) const {
    return static_cast<long long>(std::floor((t + 0.5 * o_.dt) / every_));
  }
  const DischargeOptions& o_;
  bool on_;
  double every_;
  long long done_ = -1;
};

// The blocks' freed-mass fraction now: single granules' mass over the blocks' mass (the fill's
// loose granules are not the blocks' and are left out).
double BlockFreedFraction(const DischargeScene& sc) {
  const Simulation& sim = *sc.sim;
  const auto& m = sim.particles().mass;
  std::vector<double> masses(m.begin(), m.begin() + sc.block_spheres);
  std::vector<std::array<int, 2>> pairs;
  std::vector<bool> broken;
  for (const BondState& b : sim.bonds()) {
    pairs.push_back({b.i, b.j});
    broken.push_back(b.broken);
  }
  return FreedMassFraction(masses, pairs, broken);
}

// One step's bookkeeping: the ground, the wheel torque, the time series.
void RecordStep(const DischargeOptions& o, const DischargeScene& sc, const Vec3& axis,
                bool watching, long long total_steps, DischargeLoopState* loop, DischargeSummary* s) {
  Simulation& sim = *sc.sim;
  TrackGround(o, sc, sim, watching ? &sim.watched() : nullptr, &loop->state, s);
  for (std::size_t k = 0; k < sc.brush_walls.size(); ++k)
    loop->brush_peak_angle[k] = std::max(loop->brush_peak_angle[k],
                                         std::abs(sim.walls()[sc.brush_walls[k]].hinge_angle));
  const double tq = sim.wall_loads()[sc.wheel_wall].torque.dot(axis);
  loop->torque_sum += tq;
  loop->interval_torque += tq;
  ++loop->interval_steps;
  const double t = sim.time();
  if (t >= loop->next_sample - 0.5 * o.dt || sim.step_count() == total_steps) {
    const double flow = (s->landed_mass - loop->last_landed) / (t - loop->last_t);
    s->samples.push_back({t, s->landed_mass, flow,
                          static_cast<int>(sim.breakage_log().size()),
                          loop->interval_torque / loop->interval_steps, BlockFreedFraction(sc)});
    loop->last_landed = s->landed_mass;
    loop->last_t = t;
    loop->interval_torque = 0.0;
    loop->interval_steps = 0;
    loop->next_sample += o.output_interval;
  }
}

// Every breakage event's region (breakage_region.h), with the granule diameter as the reach.
void LocateBreakage(const DischargeOptions& o, const DischargeScene& sc, DischargeSummary* s) {
  const RegionGeometry g =
      MakeRegionGeometry(o.wheel, o.discharger, sc.ground_z, 2.0 * LargestRadius(*sc.sim));
  s->breakage_regions.clear();
  s->breakage_by_region.fill(0);
  for (const BreakageEvent& e : sc.sim->breakage_log()) {
    const BreakageRegion r = RegionOf(g, e.position);
    s->breakage_regions.push_back(r);
    ++s->breakage_by_region[static_cast<int>(r)];
  }
}

// The paper's responses and the run's figures, from the finished simulation.
void ComputeMetrics(const DischargeOptions& o, const DischargeScene& sc,
                    const DischargeLoopState& loop, DischargeSummary* s) {
  const Simulation& sim = *sc.sim;
  const Particles& p = sim.particles();
  for (int i = 0; i < p.size(); ++i) (i < sc.block_spheres ? s->block_mass : s->fill_mass) += p.mass[i];
  s->fed_mass = s->block_mass + s->fill_mass;
  s->fill_granules = p.size() - sc.block_spheres;
  s->steps = sim.step_count();
  s->bonds_broken = static_cast<int>(sim.breakage_log().size());
  s->broken_bond_fraction = BrokenBondFraction(s->bonds_broken, s->bonds_formed);
  s->freed_mass_fraction = BlockFreedFraction(sc);
  s->zone_masses = ZoneMasses(s->landings, o.zones);
  s->cv_percent = UniformityCvPercent(s->zone_masses);
  s->revolutions = std::abs(o.speed_rpm) / 60.0 * sim.time();
  s->mass_per_revolution = s->revolutions > 0.0 ? s->landed_mass / s->revolutions : 0.0;
  const WheelFigures& wf = sc.discharger.wheel_figures;
  Eq3Inputs eq3;
  eq3.outer_diameter = wf.outer_diameter;
  eq3.length = wf.length;
  eq3.groove_area = wf.groove_area;
  eq3.pitch = wf.circumferential_pitch;
  eq3.driving = o.discharger.brush_gap;
  s->eq3_mass_per_revolution = Eq3MassPerRevolution(eq3);
  std::vector<double> times, flows;
  for (const DischargeSample& x : s->samples) {
    times.push_back(x.time);
    flows.push_back(x.mass_flow);
  }
  s->steady = FindSteadyDischarge(times, flows, s->landings, o.zones, o.ground_speed, o.speed_rpm);
  s->mean_wheel_torque = s->steps > 0 ? loop.torque_sum / s->steps : 0.0;
  s->census = Census(sc, loop.state);
  s->brush.compliant = !sc.brush_walls.empty();
  if (s->brush.compliant) {
    s->brush.hinge = sim.walls()[sc.brush_walls[0]].hinge;
    s->brush.peak_angle = loop.brush_peak_angle;
    for (int w : sc.brush_walls) s->brush.final_angle.push_back(sim.walls()[w].hinge_angle);
  }
  LocateBreakage(o, sc, s);
  s->neighbor_builds = sim.neighbor_builds();
  s->neighbor_build_seconds = sim.neighbor_build_seconds();
  for (int k = 0; k < ThreadSplit::kPhases; ++k)
    s->thread_work_seconds.push_back(
        sim.thread_split().total_busy(static_cast<ThreadSplit::Phase>(k)));
}

}  // namespace

DischargeSummary RunDischarge(const DischargeOptions& o,
                              const std::function<void(const DischargeProgress&)>& progress) {
  std::string why;
  if (!o.IsValid(&why)) ThrowInput("discharge: " + why);
  const auto start = std::chrono::steady_clock::now();
  const DischargeBlock block = ReadDischargeBlock(o.block_file);
  DischargeScene sc = BuildDischargeScene(o, block);
  if (o.scene_hook) o.scene_hook(sc);
  Simulation& sim = *sc.sim;
  DischargeSummary s;
  s.spheres = sim.particles().size();
  s.bonds_formed = static_cast<int>(sim.bonds().size());
  CheckTimeStep(o, sim, &s);
  if (o.speed_rpm < 0.0) {  // allowed (DischargeOptions): a reversal, said once and recorded
    const std::string w = "speed " + std::to_string(o.speed_rpm) +
                          " r/min: the wheel turns in reverse, its top moving away from the "
                          "outlet side (+y); a negative --speed means a reversed wheel";
    s.warnings.push_back(w);
    if (o.log) o.log("warning: " + w);
  }
  std::unique_ptr<RunWriter> writer = MakeFrameWriter(o);

  DischargeLoopState loop;
  loop.state = sc.initial_state;
  loop.next_sample = o.output_interval;
  loop.brush_peak_angle.assign(sc.brush_walls.size(), 0.0);
  const long long total_steps = static_cast<long long>(std::ceil(o.duration / o.dt - 0.5));
  const CheckpointOptions& ck = o.checkpoint;
  SnapshotSchedule snapshots(o);
  bool watching = false;
  const Vec3 axis = sc.discharger.wheel_axis.normalized();
  RunLoopHooks hooks;
  hooks.begin = [&] {
    if (writer) writer->Begin(sim, DischargeManifest(o));
  };
  hooks.save = [&](CheckpointData* c, const std::filesystem::path& dir) {
    SaveDischargeState(s, loop, c);
    if (writer) writer->SaveCheckpoint(c, dir);
  };
  hooks.restore = [&](const CheckpointData& c, const std::filesystem::path& from) {
    RestoreDischargeState(c, &s, &loop);
    if (writer) writer->Resume(sim, c, from);
  };
  hooks.after_step = [&] {
    sc.feed.Create(sim, &loop.state);
    RecordStep(o, sc, axis, watching, total_steps, &loop, &s);
    if (writer) writer->MaybeWrite(sim);
    snapshots.AfterStep(sc, s);
    return true;
  };
  if (progress) {
    hooks.progress = [&](const RunLoopProgress& p) {
      progress({sim.time(), o.duration, p.steps_per_second, p.seconds_left,
                static_cast<int>(s.landings.size()), static_cast<int>(sim.breakage_log().size())});
    };
  }
  RunLoopOptions lo{"", ck, total_steps};
  if (ck.enabled() || ck.resuming()) {
    const RunKey key = DischargeRunKeyFields(o);
    lo.run_key = key.Digest();
    lo.run_key_fields = key.fields().dump();
  }
  RunLoop run(&sim, lo, std::move(hooks));
  const bool resumed = run.Start();
  if (!resumed) sc.feed.Create(sim, &loop.state);
  watching = WatchGround(o, sc, sim);
  snapshots.Start(sc, s, resumed);
  run.Run();

  ComputeMetrics(o, sc, loop, &s);
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (writer) writer->Finish(sim, {{"discharge", s.ToJson()}}, DischargeH5Tables(o, s));
  if (!o.out_dir.empty()) {
    WriteOutputs(o, s, sim.breakage_log());
    WriteBreakageMap(o, sc, s);
  }
  return s;
}

}  // namespace bpm
