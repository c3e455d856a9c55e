#include "dfsi/scene/scene.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "dfsi/core/error.hpp"

namespace dfsi::scene {

namespace {

// "in [lo, hi]", "> 0", "≥ lo": what a range check would accept, for its message.
std::string valid_range(double lo, double hi) {
  if (lo == 1e-300 && hi == 1e300) return "> 0";
  if (hi == 1e300) return fmt::format(">= {}", lo);
  if (lo == -1e300) return fmt::format("<= {}", hi);
  return fmt::format("in [{}, {}]", lo, hi);
}

// One TOML table with the keys read from it; finish() refuses the rest. A table built from a
// CSV line has no source position: `line` gives it.
class Section {
 public:
  Section(const toml::table& t, std::string name, const std::filesystem::path& file, int line = 0)
      : table_(t), name_(std::move(name)), file_(file), line_(line) {}

  [[noreturn]] void error(const toml::node* n, const std::string& key, const std::string& reason) const {
    const auto line = line_ > 0 ? line_ : n ? n->source().begin.line : table_.source().begin.line;
    fail("{}:{}: [{}] {}: {}", file_.string(), line, name_, key, reason);
  }
  const toml::node* node(const std::string& key) {
    used_.insert(key);
    return table_.get(key);
  }
  bool has(const std::string& key) const { return table_.contains(key); }

  double number(const std::string& key, std::optional<double> fallback = {}, double lo = -1e300, double hi = 1e300) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      error(nullptr, key, "missing (a number is required)");
    }
    const auto v = n->value<double>();
    if (!v) error(n, key, fmt::format("must be a number {}", valid_range(lo, hi)));
    // NaN passes `x < lo || x > hi`: refuse it, and infinities, by name
    if (!std::isfinite(*v)) error(n, key, fmt::format("must be a finite number {}, not {}", valid_range(lo, hi), *v));
    if (*v < lo || *v > hi) error(n, key, fmt::format("must be {}, not {}", valid_range(lo, hi), *v));
    return *v;
  }
  // A whole number (2, not 2.5) in [lo, hi].
  int integer(const std::string& key, std::optional<int> fallback, int lo, int hi) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      error(nullptr, key, fmt::format("missing (a whole number in [{}, {}])", lo, hi));
    }
    return whole(n, key, n->value<double>(), lo, hi);
  }
  int whole(const toml::node* n, const std::string& key, std::optional<double> v, int lo, int hi) const {
    if (!v || !std::isfinite(*v) || *v != std::floor(*v) || *v < lo || *v > hi)
      error(n, key, fmt::format("must be a whole number in [{}, {}], not {}", lo, hi, n ? format_node(*n) : "nothing"));
    return int(*v);
  }
  bool boolean(const std::string& key, bool fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (!n->is_boolean()) error(n, key, "must be true or false");
    return *n->value<bool>();
  }
  std::string text(const std::string& key, std::optional<std::string> fallback, const std::set<std::string>& allowed) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      error(nullptr, key, "missing");
    }
    const auto v = n->value<std::string>();
    if (!v) error(n, key, "must be a string");
    if (!allowed.empty() && !allowed.count(*v)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      error(n, key, fmt::format("'{}' is not one of {}", *v, list));
    }
    return *v;
  }
  std::array<double, 3> vector(const std::string& key, int dim, std::optional<std::array<double, 3>> fallback = {}) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      error(nullptr, key, fmt::format("missing (an array of {} numbers)", dim));
    }
    const toml::array* a = n->as_array();
    if (!a || int(a->size()) != dim) error(n, key, fmt::format("must be an array of {} numbers", dim));
    std::array<double, 3> out{};
    for (int d = 0; d < dim; ++d) {
      const auto v = (*a)[d].value<double>();
      if (!v || !std::isfinite(*v)) error(n, key, fmt::format("must hold {} finite numbers", dim));
      out[d] = *v;
    }
    return out;
  }
  // An array of `dim` whole numbers in [lo, hi].
  std::array<int, 3> integers(const std::string& key, int dim, int lo, int hi) {
    const toml::node* n = node(key);
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a || int(a->size()) != dim) error(n, key, fmt::format("must be an array of {} whole numbers in [{}, {}]", dim, lo, hi));
    std::array<int, 3> out{1, 1, 1};
    for (int d = 0; d < dim; ++d) out[d] = whole(&(*a)[d], key, (*a)[d].value<double>(), lo, hi);
    return out;
  }
  // Numbers, or strings that are expressions of x, y, z and t (scene/expression.hpp); zeros if
  // absent.
  std::array<Expression, 3> expressions(const std::string& key, int dim) {
    std::array<Expression, 3> out{};
    const toml::node* n = node(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a || int(a->size()) != dim) error(n, key, fmt::format("must be an array of {} numbers or expressions", dim));
    for (int d = 0; d < dim; ++d) {
      const toml::node& e = (*a)[d];
      if (const auto v = e.value<double>()) {
        if (!std::isfinite(*v)) error(n, key, "must hold finite numbers, or expressions of x, y, z and t");
        out[d] = *v;
      } else if (const auto text = e.value<std::string>())
        out[d] =
            Expression::parse(*text, fmt::format("{}:{}: [{}] {}[{}]", file_.string(), e.source().begin.line, name_, key, d));
      else error(n, key, "must hold numbers, or strings that are expressions of x, y, z and t");
    }
    return out;
  }
  const toml::table& table() const { return table_; }
  void finish() const {
    for (const auto& [k, v] : table_)
      if (!used_.count(std::string(k.str()))) error(&v, std::string(k.str()), "unknown key");
  }

 private:
  static std::string format_node(const toml::node& n) {
    std::ostringstream out;
    n.visit([&](const auto& value) { out << value; });
    return out.str();
  }

  const toml::table& table_;
  std::string name_;
  std::filesystem::path file_;
  int line_ = 0;
  std::set<std::string> used_;
};

const toml::table& sub_table(const toml::table& root, const std::string& name, const std::filesystem::path& file, bool required) {
  static const toml::table empty;
  const toml::node* n = root.get(name);
  if (!n) {
    if (required) fail("{}: section [{}] is missing", file.string(), name);
    return empty;
  }
  if (!n->is_table()) fail("{}:{}: {} must be a table", file.string(), n->source().begin.line, name);
  return *n->as_table();
}

// Each table of the array of tables [[name]], read by f and then finished (unknown keys refused).
template <class F>
void for_each_entry(const toml::table& root, const std::string& name, const std::filesystem::path& file, F&& f) {
  const toml::node* n = root.get(name);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) fail("{}:{}: {} entries are written [[{}]]", file.string(), n->source().begin.line, name, name);
  for (const auto& e : *a) {
    if (!e.is_table()) fail("{}:{}: a [[{}]] must be a table", file.string(), e.source().begin.line, name);
    Section s(*e.as_table(), name, file);
    f(s);
    s.finish();
  }
}

ParticleSpec read_particle(Section& s, int dim) {
  ParticleSpec p;
  p.shape = s.text("shape", {},
                   dim == 2 ? std::set<std::string>{"disk", "ellipse", "rectangle", "gaussian_bump"}
                            : std::set<std::string>{"sphere", "ellipsoid", "block", "gaussian_bump"});
  if (p.shape == "gaussian_bump") {  // (7-1): a fixed body, its origin may lie outside the domain
    p.bump = {s.number("height", {}, 1e-300), s.number("width", {}, 1e-300), s.number("half_length", {}, 1e-300),
              s.number("depth", 1.0, 0.0)};
    p.density = 1;
    p.position = s.vector("position", dim);
    p.motion = s.text("motion", std::string("fixed"), {"fixed"});
    return p;
  }
  if (p.shape == "disk" || p.shape == "sphere") p.size[0] = s.number("radius", {}, 1e-300);
  else p.size = s.vector(p.shape == "ellipse" || p.shape == "ellipsoid" ? "semi_axes" : "half_extents", dim);
  for (int d = 0; d < dim; ++d)
    if (!(p.size[d] > 0) && !(p.shape == "disk" || p.shape == "sphere")) s.error(nullptr, "size", "must be positive");
  p.density = s.number("density", {}, 1e-300);
  p.position = s.vector("position", dim);
  p.velocity = s.vector("velocity", dim, std::array<double, 3>{});
  if (dim == 2) p.euler[0] = s.number("angle", 0.0);
  else p.euler = s.vector("euler", 3, std::array<double, 3>{});
  p.motion = s.text("motion", std::string("free"), {"free", "fixed", "rotating"});
  p.hold_rotation_until = s.number("hold_rotation_until", -1e300);
  p.hold_until = s.number("hold_until", -1e300);
  if (s.has("restitution")) p.restitution = s.number("restitution", {}, 1e-300, 1);
  if (s.has("tangential_restitution")) p.tangential_restitution = s.number("tangential_restitution", {}, 1e-300, 1);
  if (s.has("friction")) p.friction = s.number("friction", {}, 0);
  return p;
}

// [collision]: the law and its parameters, in the ranges its parameters' validate() takes. A
// key of another law than the one named is refused, naming the laws it belongs to.
CollisionSpec read_collision(Section& s, double dynamic_viscosity) {
  static const std::map<std::string, std::set<std::string>>
      keys{{"soft_sphere",
            {"restitution", "tangential_restitution", "friction", "contact_time", "contact_steps", "collision_course", "range",
             "substeps", "lubrication", "lubrication_cells", "lubrication_roughness"}},
           {"simplified_spring", {"restitution", "collision_course", "wet", "static_friction", "kinetic_friction", "substeps"}},
           {"pseudo_pressure", {"stiffness", "thickness", "cutoff", "threshold", "substeps"}},
           {"repulsion", {"epsilon", "wall_epsilon", "range"}},
           {"lennard_jones", {"energy"}}};
  CollisionSpec c;
  c.law = s.text("law", std::string("none"),
                 {"none", "soft_sphere", "simplified_spring", "pseudo_pressure", "repulsion", "lennard_jones"});
  for (const auto& [law, names] : keys)
    for (const std::string& key : names) {
      if (!s.has(key) || (c.law != "none" && keys.at(c.law).count(key))) continue;
      std::string owners;
      for (const auto& [other, other_names] : keys)
        if (other_names.count(key)) owners += (owners.empty() ? "law = \"" : "\" or \"") + other;
      s.error(s.node(key), key,
              c.law == "none" ? "is a parameter of a collision law: name one, " + owners + "\""
                              : "is not a parameter of law \"" + c.law + "\" but of " + owners + "\"");
    }
  if (c.law == "soft_sphere") {
    collision::SoftSphereParameters& p = c.soft_sphere;
    p.restitution = s.number("restitution", 0.9, 1e-300, 1);
    p.tangential_restitution = s.number("tangential_restitution", p.restitution, 1e-300, 1);
    p.friction = s.number("friction", 0.0, 0);
    p.contact_time = s.number("contact_time", 0.0, 0);
    p.contact_steps = s.number("contact_steps", 8.0, 1);
    p.max_overlap = s.number("collision_course", 0.01, 1e-300, 0.5);
    p.range = s.number("range", 0.0, 0);
    p.substeps = s.integer("substeps", 40, 4, 100000);
    // the film below the grid's resolution, in the scene's fluid (restitution is then the dry one)
    if (s.boolean("lubrication", false)) {
      p.lubrication.viscosity = dynamic_viscosity;
      p.lubrication.cells = s.number("lubrication_cells", 1.0, 1e-300);
      p.lubrication.roughness = s.number("lubrication_roughness", 1e-3, 1e-300, 0.5);
    } else {
      for (const char* key : {"lubrication_cells", "lubrication_roughness"})
        if (s.has(key)) s.error(s.node(key), key, "has no effect without lubrication = true");
    }
  } else if (c.law == "simplified_spring") {
    collision::SimplifiedSpringParameters& p = c.simplified_spring;
    p.restitution = s.number("restitution", 1.0, 0, 1);
    p.course = s.number("collision_course", 0.1, 1e-300, 0.5);
    p.viscosity = s.boolean("wet", true) ? dynamic_viscosity : 0;
    p.static_friction = s.number("static_friction", 0.0, 0);
    p.kinetic_friction = s.number("kinetic_friction", p.static_friction, 0, p.static_friction);
    p.substeps = s.integer("substeps", 40, 4, 100000);
  } else if (c.law == "pseudo_pressure") {
    collision::PseudoPressureParameters& p = c.pseudo_pressure;
    p.stiffness = s.number("stiffness", {}, 1e-300);
    p.thickness = s.number("thickness", {}, 1e-300);
    p.cutoff = s.number("cutoff", 1e-3, 1e-300, 0.49);
    p.threshold = s.number("threshold", 0.0, 0);
    p.substeps = s.integer("substeps", 10, 1, 100000);
  } else if (c.law == "repulsion") {
    collision::Repulsion& p = c.repulsion;
    p.epsilon = s.number("epsilon", {}, 1e-300);
    p.wall_epsilon = s.number("wall_epsilon", p.epsilon, 1e-300);
    p.range = s.number("range", {}, 1e-300);
  } else if (c.law == "lennard_jones") {
    c.lennard_jones.energy = s.number("energy", {}, 1e-300);
  }
  return c;
}

// CSV particles: a header naming the columns, then one particle a line. Columns: shape,
// size1[, size2, size3], density, x, y[, z][, vx, vy, vz][, angle | phi, theta, psi].
// The cells of one CSV line, without a Windows line end.
std::vector<std::string> csv_cells(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    cells.push_back(line.substr(start, comma - start));
  cells.push_back(line.substr(start));
  return cells;
}

std::vector<ParticleSpec> read_particle_csv(const std::filesystem::path& file, int dim) {
  std::ifstream in(file);
  if (!in) fail("{}: cannot open the particle file", file.string());
  std::string line;
  if (!std::getline(in, line))
    fail("{}:1: the particle file is empty: its first line names the columns (shape, size1, …, density, x, y, …)", file.string());
  static const std::set<std::string> known{"shape",
                                           "size1",
                                           "size2",
                                           "size3",
                                           "density",
                                           "x",
                                           "y",
                                           "z",
                                           "vx",
                                           "vy",
                                           "vz",
                                           "angle",
                                           "phi",
                                           "theta",
                                           "psi",
                                           "motion",
                                           "hold_rotation_until",
                                           "hold_until",
                                           "restitution",
                                           "tangential_restitution",
                                           "friction"};
  const std::vector<std::string> columns = csv_cells(line);
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (!known.count(columns[i]))
      fail(
          "{}:1: column {} '{}' is not one of shape, size1-3, density, x, y, z, vx, vy, vz, angle, phi, theta, psi, "
          "motion, hold_rotation_until, hold_until, restitution, tangential_restitution, friction",
          file.string(), i + 1, columns[i]);
  std::vector<ParticleSpec> out;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const std::vector<std::string> cells = csv_cells(line);
    if (cells.size() != columns.size())
      fail("{}:{}: {} cells, where the header names {} columns", file.string(), number, cells.size(), columns.size());
    toml::table t;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const std::string& cell = cells[i];
      if (columns[i] == "shape" || columns[i] == "motion") {
        t.insert(columns[i], cell);
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      while (end && (*end == ' ' || *end == '\t')) ++end;
      if (cell.empty() || end == cell.c_str() || *end != '\0' || !std::isfinite(v))
        fail("{}:{}: column {} '{}': '{}' is not a finite number", file.string(), number, i + 1, columns[i], cell);
      t.insert(columns[i], v);
    }
    // gather the vector columns the inline form has as arrays
    auto pack = [&](const std::string& key, std::vector<std::string> names) {
      toml::array a;
      bool any = false;
      for (int d = 0; d < int(names.size()); ++d)
        if (auto v = t.get(names[d])) {
          a.push_back(*v->value<double>());
          t.erase(names[d]);
          any = true;
        }
      if (any) t.insert(key, a);
    };
    const std::vector<std::string> xyz{"x", "y", "z"}, v{"vx", "vy", "vz"}, size{"size1", "size2", "size3"};
    pack("position", std::vector<std::string>(xyz.begin(), xyz.begin() + dim));
    pack("velocity", std::vector<std::string>(v.begin(), v.begin() + dim));
    const std::string shape = t.get("shape") ? *t.get("shape")->value<std::string>() : std::string();
    if (shape == "disk" || shape == "sphere") {
      if (auto r = t.get("size1")) {
        t.insert("radius", *r->value<double>());
        t.erase("size1");
      }
    } else {
      pack(shape == "ellipse" || shape == "ellipsoid" ? "semi_axes" : "half_extents",
           std::vector<std::string>(size.begin(), size.begin() + dim));
    }
    if (dim == 3) pack("euler", {"phi", "theta", "psi"});
    Section s(t, "particles", file, number);
    out.push_back(read_particle(s, dim));
    s.finish();
  }
  return out;
}

}  // namespace

Scene read(const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    fail("{}:{}: {}", file.string(), e.source().begin.line, std::string(e.description()));
  }
  Scene sc;
  sc.file = file;
  const auto dir = file.parent_path();
  for (const auto& [k, v] : root) {
    static const std::set<std::string> known{"domain", "fluid",    "boundary",  "method", "time",
                                             "output", "particle", "particles", "probe",  "collision"};
    if (!known.count(std::string(k.str())))
      fail("{}:{}: unknown section [{}]", file.string(), v.source().begin.line, std::string(k.str()));
  }
  {
    Section s(sub_table(root, "domain", file, true), "domain", file);
    sc.dimension = s.integer("dimension", {}, 2, 3);
    const int dim = sc.dimension;
    const auto cells = s.integers("cells", dim, 2, 1 << 20);
    for (int d = 0; d < dim; ++d) sc.cells[d] = cells[d];
    sc.lower = s.vector("lower", dim);
    sc.upper = s.vector("upper", dim);
    for (int d = 0; d < dim; ++d)
      if (!(sc.upper[d] > sc.lower[d])) s.error(s.node("upper"), "upper", "must exceed lower on every axis");
    s.finish();
  }
  const int dim = sc.dimension;
  {
    Section s(sub_table(root, "fluid", file, true), "fluid", file);
    sc.viscosity = s.number("viscosity", {}, 1e-300);
    sc.fluid_density = s.number("density", 1.0, 1e-300);
    sc.gravity = s.vector("gravity", dim, std::array<double, 3>{});
    sc.initial_velocity = s.expressions("initial_velocity", dim);  // at t = 0
    s.finish();
  }
  {
    Section s(sub_table(root, "boundary", file, false), "boundary", file);
    const char* names[6] = {"x_low", "x_high", "y_low", "y_high", "z_low", "z_high"};
    for (int f = 0; f < 2 * dim; ++f) {
      const toml::node* n = s.node(names[f]);
      if (!n) continue;
      if (auto kind = n->value<std::string>()) {
        static const std::set<std::string> plain{"wall", "slip", "periodic", "zero_gradient", "convective_outflow"};
        if (!plain.count(*kind))
          s.error(n, names[f],
                  fmt::format("'{}' is not wall, slip, periodic, zero_gradient or convective_outflow (moving_wall and inflow "
                              "need a table with a velocity)",
                              *kind));
        sc.faces[f].kind = *kind;
      } else if (const toml::table* t = n->as_table()) {
        Section face(*t, std::string("boundary.") + names[f], file);
        sc.faces[f].kind = face.text("type", {}, {"moving_wall", "inflow"});
        if (!face.has("velocity"))
          face.error(nullptr, "velocity", fmt::format("missing (an array of {} numbers or expressions)", dim));
        sc.faces[f].velocity = face.expressions("velocity", dim);
        for (int d = 0; d < dim && sc.faces[f].kind == "moving_wall"; ++d)
          if (!sc.faces[f].velocity[d].is_constant())
            face.error(face.node("velocity"), "velocity",
                       "a moving_wall's velocity is numbers (a wall moving in its own plane); an inflow's may be expressions");
        face.finish();
      } else {
        s.error(n, names[f], "must be a string or a table");
      }
    }
    s.finish();
  }
  {
    Section s(sub_table(root, "method", file, false), "method", file);
    sc.interface = s.text("interface", std::string("spm-1p"), {"spm-1p", "spm-2p", "sim", "sim-fresh"});
    sc.interface_thickness = s.number("interface_thickness", 0.0, 0);
    sc.reynolds = s.number("reynolds", 0.0, 0);
    sc.forcing_time = s.number("forcing_time", 0.0, 0);
    sc.sim_loads = s.text("sim_loads", sc.sim_loads, {"momentum", "tractions"});
    if (const toml::node* n = s.node("thickness")) {
      if (sc.interface_thickness > 0) s.error(n, "thickness", "names a rule for ξ, and interface_thickness gives ξ: give one");
      sc.thickness = s.text("thickness", {}, {"calibrated", "3-29"});
      if (sc.thickness == "3-29" && !(sc.reynolds > 0))
        s.error(n, "thickness", "\"3-29\" needs the particle Reynolds number `reynolds`");
    }
    sc.coupling = s.text("coupling", std::string("aitken"), {"explicit", "constant", "aitken", "quasi-newton"});
    sc.integrator = s.text("integrator", std::string("bdf3"), {"bdf1", "bdf2", "bdf3", "symplectic_euler"});
    sc.relaxation = s.number("relaxation", 0.5, -2, 2);
    sc.epsilon = s.number("epsilon", 0.01, 1e-300);
    sc.velocity_scale = s.number("velocity_scale", 0.0, 1e-300);  // 0: the run's own (scene_run.cpp)
    sc.length_scale = s.number("length_scale", 0.0, 1e-300);
    sc.max_subiterations = s.integer("max_subiterations", 100, 1, 100000);
    sc.converge_fluid = s.boolean("converge_fluid", sc.converge_fluid);
    s.finish();
  }
  {
    Section s(sub_table(root, "collision", file, false), "collision", file);
    sc.collision = read_collision(s, sc.fluid_density * sc.viscosity);  // μ = ρf ν
    s.finish();
  }
  {
    Section s(sub_table(root, "time", file, true), "time", file);
    sc.end_time = s.number("end", {}, 1e-300);
    sc.cfl = s.number("cfl", 0.5, 1e-6, 2);
    sc.dt_max = s.number("dt_max", 1e30, 1e-300);
    s.finish();
  }
  {
    Section s(sub_table(root, "output", file, false), "output", file);
    if (const toml::node* n = s.node("folder")) {
      const auto v = n->value<std::string>();
      if (!v) s.error(n, "folder", "must be a string");
      sc.output = std::filesystem::path(*v).is_absolute() ? std::filesystem::path(*v) : dir / *v;
    } else {
      sc.output = dir / "results";
    }
    sc.vti_interval = s.number("vti_interval", 0.0, 0);
    s.finish();
  }
  for_each_entry(root, "particle", file, [&](Section& s) { sc.particles.push_back(read_particle(s, dim)); });
  {
    Section s(sub_table(root, "particles", file, false), "particles", file);
    if (s.has("file")) {
      const auto name = s.text("file", {}, {});
      const auto more =
          read_particle_csv(std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : dir / name, dim);
      sc.particles.insert(sc.particles.end(), more.begin(), more.end());
    }
    s.finish();
  }
  for_each_entry(root, "probe", file, [&](Section& s) {
    ProbeSpec p;
    p.name = s.text("name", {}, {});
    if (p.name.empty()) s.error(s.node("name"), "name", "must not be empty");
    for (const ProbeSpec& q : sc.probes)
      if (q.name == p.name) s.error(s.node("name"), "name", fmt::format("probe '{}' is named twice", p.name));
    p.position = s.vector("position", dim);
    for (int d = 0; d < dim; ++d)
      if (!(p.position[d] >= sc.lower[d] && p.position[d] <= sc.upper[d]))
        s.error(s.node("position"), "position",
                fmt::format("probe '{}' at {} = {} lies outside the domain [{}, {}]", p.name, "xyz"[d], p.position[d],
                            sc.lower[d], sc.upper[d]));
    p.quantity = s.text("quantity", std::string("velocity"), {"velocity", "pressure"});
    sc.probes.push_back(p);
  });
  for (std::size_t i = 0; i < sc.particles.size(); ++i) {
    const ParticleSpec& p = sc.particles[i];
    if (sc.collision.law == "none" && (p.restitution || p.tangential_restitution || p.friction))
      fail("{}: particle {} gives its surface (restitution, friction), but no [collision] law makes bodies touch", file.string(),
           i);
    if (sc.collision.law != "none" && sc.collision.law != "soft_sphere" &&
        (p.restitution || p.tangential_restitution || p.friction))
      fail("{}: particle {} gives its surface (restitution, friction), which only law = \"soft_sphere\" takes per particle",
           file.string(), i);
  }
  for (const auto& p : sc.particles)
    for (int d = 0; d < dim && p.motion != "fixed"; ++d)
      if (!(p.position[d] > sc.lower[d] && p.position[d] < sc.upper[d]))
        fail("{}: a {} particle at coordinate {} = {} lies outside the domain [{}, {}]", file.string(), p.shape, "xyz"[d],
             p.position[d], sc.lower[d], sc.upper[d]);
  return sc;
}

}  // namespace dfsi::scene
