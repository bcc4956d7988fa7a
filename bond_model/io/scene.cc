#include "bond_model/io/scene.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bond_model/geometry/mesh_tools.h"
#include "bond_model/geometry/stl.h"
#include "bond_model/io/bond_table.h"
#include "bond_model/io/scene_checks.h"
#include "util/error.h"
#include "util/toml_reader.h"
#include "util/units.h"

namespace bpm {
namespace {

RollingModel ParseRollingModel(TomlTableReader& r) {
  const std::string s = r.String("rolling_model", "type_a");
  RollingModel m = RollingModel::kTypeA;
  if (!RollingModelFromName(s, &m))
    r.Fail("rolling_model", RollingModelChoices() + ", got \"" + s + "\"");
  return m;
}

void ReadSimulation(const toml::table& root, Scene* sc) {
  const toml::table* t = root["simulation"].as_table();
  if (!t) ThrowInputAt(sc->path, 1, "[simulation]", "required table is missing");
  TomlTableReader r(*t, sc->path, "[simulation]");
  SimulationOptions& o = sc->options;
  o.dt = r.RequiredNumber("dt");
  r.RequirePositive("dt", o.dt);
  sc->duration = r.RequiredNumber("duration");
  r.RequirePositive("duration", sc->duration);
  o.gravity = r.Vector("gravity", Vec3(0, 0, -9.81));
  sc->output_interval = r.Number("output_interval", 0.0);
  r.RequireNonNegative("output_interval", sc->output_interval);
  o.threads = r.IntegerInRange("threads", 0, 0, 4096);  // 0: OpenMP default
  const long long seed = r.Integer("seed", 0);
  if (seed < 0) r.Fail("seed", "must be >= 0");
  sc->seed = static_cast<std::uint64_t>(seed);
  o.skin = r.Number("skin", 0.0);
  r.RequireNonNegative("skin", o.skin);
  o.max_overlap_fraction = r.Number("max_overlap_fraction", 0.5);
  r.RequirePositive("max_overlap_fraction", o.max_overlap_fraction);
  const std::string clip = r.String("normal_force_clip", "none");
  if (clip == "none") o.contact.clip = NormalForceClip::kNone;
  else if (clip == "zero") o.contact.clip = NormalForceClip::kZero;
  else r.Fail("normal_force_clip", "expected \"none\" or \"zero\"");
  r.Finish();
}

void ReadMaterials(const toml::table& root, Scene* sc) {
  const auto mats = TableArray(root, "material", sc->path);
  if (mats.empty()) ThrowInputAt(sc->path, 1, "[[material]]", "at least one material is required");
  int k = 0;
  for (const toml::table* t : mats) {
    TomlTableReader r(*t, sc->path, "[[material]] #" + std::to_string(++k));
    Material m;
    m.name = r.RequiredString("name");
    m.density = r.RequiredNumber("density");
    r.RequirePositive("density", m.density);
    m.youngs_modulus = r.RequiredNumber("youngs_modulus");
    r.RequirePositive("youngs_modulus", m.youngs_modulus);
    m.poisson_ratio = r.RequiredNumber("poisson_ratio");
    r.RequireRange("poisson_ratio", m.poisson_ratio, 0.0, 0.5, false, true);
    r.Finish();
    for (int q = 0; q < sc->materials.size(); ++q)
      if (sc->materials.material(q).name == m.name) r.Fail("name", "material defined twice");
    sc->materials.AddMaterial(m);
  }
  k = 0;
  for (const toml::table* t : TableArray(root, "interaction", sc->path)) {
    TomlTableReader r(*t, sc->path, "[[interaction]] #" + std::to_string(++k));
    const auto names = r.StringArray("materials");
    if (names.size() != 2) r.Fail("materials", "expected two material names [\"a\", \"b\"]");
    Interaction in;
    in.material_a = names[0];
    in.material_b = names[1];
    for (const auto& nm : names) {
      bool found = false;
      for (int q = 0; q < sc->materials.size(); ++q) found |= sc->materials.material(q).name == nm;
      if (!found) r.Fail("materials", "unknown material \"" + nm + "\"");
    }
    in.restitution = r.RequiredNumber("restitution");
    r.RequireRange("restitution", in.restitution, 0.0, 1.0, true, false);
    in.static_friction = r.RequiredNumber("static_friction");
    r.RequireNonNegative("static_friction", in.static_friction);
    in.rolling_friction = r.Number("rolling_friction", 0.0);
    r.RequireNonNegative("rolling_friction", in.rolling_friction);
    in.rolling_model = ParseRollingModel(r);
    r.Finish();
    sc->materials.SetInteraction(in);
  }
}

int MaterialIndex(TomlTableReader& r, const Scene& sc) {
  const std::string name = r.RequiredString("material");
  for (int q = 0; q < sc.materials.size(); ++q)
    if (sc.materials.material(q).name == name) return q;
  r.Fail("material", "unknown material \"" + name + "\"");
}

int LineOfTable(const toml::table& t) { return static_cast<int>(t.source().begin.line); }

std::string Resolve(const std::string& base, const std::string& file) {
  std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base) / p).string();
}

// "id x y z" per line (metres), the layout of the LIGGGHTS peer benchmark's positions files;
// '#' starts a comment.
void ReadPositionsFile(const std::string& path, const ParticleSpec& proto, Scene* sc) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    ThrowInput(path + ": cannot open positions file (" +
               (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file") + ")");
  std::ifstream in(path);
  if (!in) ThrowInput(path + ": cannot open positions file");
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream s(line);
    double id, x, y, z;
    if (!(s >> id)) continue;  // blank line
    std::string rest;
    if (!(s >> x >> y >> z) || (s >> rest))
      ThrowInputAt(path, lineno, "", "expected \"id x y z\" (m), four finite numbers");
    ParticleSpec p = proto;
    p.position = Vec3(x, y, z);
    sc->particles.push_back(p);
    sc->particle_sources.push_back(Where(path, lineno));
  }
  if (sc->particles.empty()) ThrowInput(path + ": no particle positions found");
}

void ReadParticles(const toml::table& root, const std::string& base, Scene* sc) {
  int k = 0;
  for (const toml::table* t : TableArray(root, "particle", sc->path)) {
    TomlTableReader r(*t, sc->path, "[[particle]] #" + std::to_string(++k));
    ParticleSpec p;
    p.material = MaterialIndex(r, *sc);
    p.radius = r.RequiredNumber("radius");
    r.RequirePositive("radius", p.radius);
    p.velocity = r.Vector("velocity", Vec3::Zero());
    p.angular_velocity = r.Vector("angular_velocity", Vec3::Zero());
    p.fixed = r.Bool("fixed", false);
    p.group = r.IntegerInRange("group", -1, -1, 1 << 30);
    if (r.Has("positions_file")) {
      const std::string f = Resolve(base, r.String("positions_file", ""));
      r.Finish();
      sc->input_files.push_back(f);
      ReadPositionsFile(f, p, sc);
      continue;
    }
    p.position = r.RequiredVector("position");
    r.Finish();
    sc->particles.push_back(p);
    sc->particle_sources.push_back(Where(sc->path, LineOfTable(*t)) + " [[particle]] #" +
                                   std::to_string(k));
  }
  if (sc->particles.empty()) ThrowInputAt(sc->path, 1, "[[particle]]", "no particles given");
}

void ReadWalls(const toml::table& root, const std::string& base, Scene* sc) {
  int k = 0;
  for (const toml::table* t : TableArray(root, "wall", sc->path)) {
    TomlTableReader r(*t, sc->path, "[[wall]] #" + std::to_string(++k));
    Wall w;
    w.name = r.String("name", "wall" + std::to_string(k));
    const std::string type = r.RequiredString("type");
    w.material = MaterialIndex(r, *sc);
    w.motion.velocity = r.Vector("velocity", Vec3::Zero());
    w.motion.rotation_axis = r.Vector("rotation_axis", Vec3::UnitX());
    w.motion.rotation_point = r.Vector("rotation_point", Vec3::Zero());
    w.motion.angular_speed = RpmToRadPerSecond(r.Number("rpm", 0.0));
    w.motion.start_time = r.Number("start_time", 0.0);
    if (w.motion.angular_speed != 0.0 && !(w.motion.rotation_axis.norm() > 0.0))
      r.Fail("rotation_axis", "must be non-zero");
    if (type == "plane") {
      w.type = WallType::kPlane;
      w.point = r.RequiredVector("point");
      w.normal = r.RequiredVector("normal");
      if (!(w.normal.norm() > 0.0)) r.Fail("normal", "must be non-zero");
      w.surface_velocity = r.Vector("surface_velocity", Vec3::Zero());
      if (std::abs(w.surface_velocity.dot(w.normal.normalized())) > 1e-12 * (1 + w.surface_velocity.norm()))
        r.Fail("surface_velocity", "must lie in the plane (perpendicular to normal)");
    } else if (type == "mesh") {
      w.type = WallType::kMesh;
      const std::string f = Resolve(base, r.RequiredString("stl"));
      const double scale = r.Number("stl_scale", 1.0);
      r.RequirePositive("stl_scale", scale);
      sc->input_files.push_back(f);
      w.mesh = std::make_shared<TriMesh>(ReadStl(f, scale));
      w.convex = r.Bool("convex", false);
      const double smooth_deg = r.Number("smooth_angle_deg", RadiansToDegrees(w.smooth_angle));
      if (!(smooth_deg >= 0.0 && smooth_deg < 90.0))
        r.Fail("smooth_angle_deg",
               "expected an angle in degrees in [0, 90), got " + std::to_string(smooth_deg));
      w.smooth_angle = DegreesToRadians(smooth_deg);
      // closed = true: the mesh must be a closed, outward-oriented surface (a wheel, a box).
      if (r.Bool("closed", false)) {
        const WatertightReport wt = CheckWatertight(*w.mesh);
        if (!wt.OutwardClosed()) r.Fail("closed", f + ": the mesh is not closed: " + wt.Summary());
      }
    } else {
      r.Fail("type", "expected \"plane\" or \"mesh\", got \"" + type + "\"");
    }
    r.Finish();
    sc->walls.push_back(w);
  }
}

void ReadBonds(const toml::table& root, Scene* sc) {
  const toml::node* n = root.get("bonds");
  if (!n) return;
  const toml::table* t = n->as_table();
  if (!t) ThrowInputAt(sc->path, static_cast<int>(n->source().begin.line), "bonds", "expected a table [bonds]");
  sc->options.bonds = ReadBondTable(*t, sc->path);
  sc->has_bonds = true;
  sc->options.auto_bond = true;
}

void ReadOutput(const toml::table& root, Scene* sc) {
  const toml::table* t = root["output"].as_table();
  if (!t) return;
  TomlTableReader r(*t, sc->path, "[output]");
  sc->particles_csv = r.Bool("particles_csv", true);
  r.Finish();
}

Scene ParseScene(const toml::table& root, const std::string& name, const std::string& base) {
  Scene sc;
  sc.path = name;
  sc.input_files.push_back(name);
  RequireKnownTopLevel(root, name,
                       {"simulation", "material", "interaction", "particle", "wall", "bonds", "output"});
  ReadSimulation(root, &sc);
  ReadMaterials(root, &sc);
  ReadParticles(root, base, &sc);
  ReadWalls(root, base, &sc);
  ReadBonds(root, &sc);
  ReadOutput(root, &sc);
  CheckSceneGeometry(sc);
  std::vector<int> used;
  auto use = [&](int m) {
    for (int u : used) if (u == m) return;
    used.push_back(m);
  };
  for (const auto& p : sc.particles) use(p.material);
  for (int a : used)
    for (const auto& w : sc.walls)
      if (!sc.materials.has_pair(a, w.material))
        ThrowInputAt(name, 1, "[[interaction]]",
                     "no interaction for materials '" + sc.materials.material(a).name + "' and '" +
                         sc.materials.material(w.material).name + "'");
  for (int a : used)
    for (int b : used)
      if (!sc.materials.has_pair(a, b))
        ThrowInputAt(name, 1, "[[interaction]]",
                     "no interaction for materials '" + sc.materials.material(a).name + "' and '" +
                         sc.materials.material(b).name + "'");
  return sc;
}

}  // namespace

Scene LoadScene(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  return ParseScene(root, path, std::filesystem::path(path).parent_path().string());
}

Scene LoadSceneFromString(const std::string& text, const std::string& name,
                          const std::string& base_dir) {
  return ParseScene(ParseTomlString(text, name), name, base_dir);
}

std::unique_ptr<Simulation> BuildSimulation(const Scene& scene) {
  auto sim = std::make_unique<Simulation>(scene.materials, scene.options);
  for (const auto& p : scene.particles) sim->AddParticle(p);
  for (const auto& w : scene.walls) sim->AddWall(w);
  return sim;
}

}  // namespace bpm
