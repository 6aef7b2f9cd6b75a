#include "analysis/readers.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "analysis/ensemble.hpp"
#include "dem/common/check.hpp"
#include "dem/common/error.hpp"
#include "dem/io/h5.hpp"
#include "dem/io/input_file.hpp"
#include "dem/io/packing_schema.hpp"

namespace adem::analysis {

namespace {

namespace fs = std::filesystem;
using check::format_value;
namespace schema = io::packing_schema;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

std::vector<std::string> split_char(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("", path.string() + ": cannot open the file");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// A finite number filling the whole token; `where` says file and line for the message.
double number(const std::string& token, const std::string& where, const std::string& what) {
  const std::string t = trim(token);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size())
    throw InputError("", where + ": " + what + " '" + t + "' is not a number");
  if (!std::isfinite(v)) throw InputError("", where + ": " + what + " is not a finite number (got " + t + ")");
  return v;
}

bool is_number(const std::string& t) {
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  return !t.empty() && end == t.c_str() + t.size();
}

std::string at(const fs::path& path, std::size_t line) { return path.string() + ":" + std::to_string(line + 1); }

// Column lookup: the first of the accepted names that is present.
std::optional<std::size_t> column(const std::vector<std::string>& names, std::initializer_list<const char*> accepted) {
  for (const char* a : accepted) {
    const auto it = std::find(names.begin(), names.end(), a);
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  }
  return std::nullopt;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

// The column layout of a positions + radii table, or an InputError naming what is missing.
struct Columns {
  std::size_t x = 0, y = 0, z = 0, size = 0;
  bool diameter = false;
};

Columns find_columns(const std::vector<std::string>& names, const std::string& where, bool lammps) {
  Columns c;
  const auto x = lammps ? column(names, {"x", "xu", "xs"}) : column(names, {"x"});
  const auto y = lammps ? column(names, {"y", "yu", "ys"}) : column(names, {"y"});
  const auto z = lammps ? column(names, {"z", "zu", "zs"}) : column(names, {"z"});
  const auto r = column(names, {"radius", "r"});
  const auto d = column(names, {"diameter", "d"});
  std::string missing;
  if (!x) missing += " x";
  if (!y) missing += " y";
  if (!z) missing += " z";
  if (!r && !d) missing += " radius (or diameter)";
  if (!missing.empty())
    throw InputError("", where + ": missing column(s)" + missing + " (have: " + joined(names) + ")");
  c.x = *x;
  c.y = *y;
  c.z = *z;
  c.diameter = !r;
  c.size = r ? *r : *d;
  return c;
}

void finish(Packing& p, const fs::path& path, const ReadOptions& o) {
  if (o.box) {
    p.box_x = (*o.box)[0];
    p.box_y = (*o.box)[1];
  }
  if (o.periodic) {
    p.periodic_x = (*o.periodic)[0];
    p.periodic_y = (*o.periodic)[1];
  }
  validate(p, path.string());
  for (Vec3& x : p.position) {
    if (p.periodic_x) x.x() -= p.box_x * std::floor(x.x() / p.box_x);
    if (p.periodic_y) x.y() -= p.box_y * std::floor(x.y() / p.box_y);
  }
}

void require_box(const Packing& p, bool have_box, const fs::path& path, const ReadOptions& o, const char* how) {
  if (!have_box && !o.box)
    throw InputError("box", std::string("not given for ") + path.string() + ": use --box LX,LY or " + how);
  (void)p;
}

// --------------------------------------------------------------------------------------------------------------
LoadedPacking read_csv(const fs::path& path, const ReadOptions& o) {
  const auto lines = read_lines(path);
  LoadedPacking out;
  out.format = Format::csv;
  Packing& p = out.packing;
  bool have_box = false;
  std::vector<std::string> names;
  char sep = ',';
  std::size_t header_line = 0;
  Columns cols;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string line = trim(lines[k]);
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::string body = lower(trim(line.substr(1)));
      auto value_of = [&](const std::string& key) -> std::optional<std::string> {
        if (body.rfind(key, 0) != 0) return std::nullopt;
        std::string rest = trim(body.substr(key.size()));
        if (!rest.empty() && (rest[0] == ':' || rest[0] == '=')) rest = trim(rest.substr(1));
        return rest;
      };
      if (const auto b = value_of("box")) {
        std::string t = *b;
        std::replace(t.begin(), t.end(), ' ', ',');
        std::vector<std::string> parts;
        for (const auto& s : split_char(t, ','))
          if (!s.empty()) parts.push_back(s);
        if (parts.size() != 2) throw InputError("", at(path, k) + ": box line must be '# box: LX, LY'");
        p.box_x = number(parts[0], at(path, k), "box length");
        p.box_y = number(parts[1], at(path, k), "box length");
        have_box = true;
      } else if (const auto q = value_of("periodic")) {
        const auto f = parse_periodic("periodic", *q);
        p.periodic_x = f[0];
        p.periodic_y = f[1];
      }
      continue;
    }
    if (names.empty()) {
      sep = line.find(',') != std::string::npos ? ',' : ' ';
      for (auto& n : sep == ',' ? split_char(line, ',') : split_ws(line)) names.push_back(lower(n));
      header_line = k;
      cols = find_columns(names, at(path, k), false);
      continue;
    }
    const auto f = sep == ',' ? split_char(line, ',') : split_ws(line);
    if (f.size() != names.size())
      throw InputError("", at(path, k) + ": " + std::to_string(f.size()) + " fields, the header (line " +
                               std::to_string(header_line + 1) + ") has " + std::to_string(names.size()));
    const std::string where = at(path, k);
    p.position.emplace_back(number(f[cols.x], where, "x"), number(f[cols.y], where, "y"), number(f[cols.z], where, "z"));
    const double s = number(f[cols.size], where, cols.diameter ? "diameter" : "radius");
    p.radius.push_back(cols.diameter ? 0.5 * s : s);
  }
  if (names.empty()) throw InputError("", path.string() + ": empty file (no header line)");
  if (p.position.empty()) throw InputError("", path.string() + ": no particles after the header");
  require_box(p, have_box, path, o, "a '# box: LX, LY' line");
  finish(p, path, o);
  return out;
}

// --------------------------------------------------------------------------------------------------------------
// key=value and key="quoted value" pairs of an extended-XYZ comment line (keys lower-cased).
std::map<std::string, std::string> xyz_keys(const std::string& s) {
  std::map<std::string, std::string> kv;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t k0 = i;
    while (i < s.size() && s[i] != '=' && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::string key = lower(s.substr(k0, i - k0));
    if (i >= s.size() || s[i] != '=') continue;
    ++i;
    std::string value;
    if (i < s.size() && s[i] == '"') {
      const std::size_t e = s.find('"', i + 1);
      value = s.substr(i + 1, (e == std::string::npos ? s.size() : e) - i - 1);
      i = e == std::string::npos ? s.size() : e + 1;
    } else {
      const std::size_t v0 = i;
      while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      value = s.substr(v0, i - v0);
    }
    if (!key.empty()) kv[key] = value;
  }
  return kv;
}

LoadedPacking read_xyz(const fs::path& path, const ReadOptions& o) {
  const auto lines = read_lines(path);
  // Frames: "N", comment, N lines; keep the last complete one.
  std::size_t k = 0, frame = lines.size();
  while (k < lines.size()) {
    const std::string head = trim(lines[k]);
    if (head.empty()) {
      ++k;
      continue;
    }
    const double n = number(head, at(path, k), "particle count");
    if (n < 1.0 || n != std::floor(n)) throw InputError("", at(path, k) + ": particle count must be an integer >= 1");
    const auto count = static_cast<std::size_t>(n);
    if (k + 2 + count > lines.size())
      throw InputError("", at(path, k) + ": frame declares " + std::to_string(count) + " particles but the file ends after " +
                               std::to_string(lines.size() - std::min(lines.size(), k + 2)));
    frame = k;
    k += 2 + count;
  }
  if (frame == lines.size()) throw InputError("", path.string() + ": empty file");
  const auto count = static_cast<std::size_t>(std::stod(trim(lines[frame])));
  const std::string comment = lines[frame + 1];
  const auto kv = xyz_keys(comment);

  LoadedPacking out;
  out.format = Format::xyz;
  Packing& p = out.packing;
  bool have_box = false;
  if (const auto it = kv.find("lattice"); it != kv.end()) {
    const auto v = split_ws(it->second);
    if (v.size() != 9) throw InputError("", at(path, frame + 1) + ": Lattice must have 9 numbers");
    std::array<double, 9> m{};
    for (std::size_t a = 0; a < 9; ++a) m[a] = number(v[a], at(path, frame + 1), "Lattice entry");
    if (m[1] != 0.0 || m[2] != 0.0 || m[3] != 0.0 || m[5] != 0.0 || m[6] != 0.0 || m[7] != 0.0)
      throw InputError("", at(path, frame + 1) + ": only orthogonal Lattice boxes are supported");
    p.box_x = m[0];
    p.box_y = m[4];
    have_box = true;
  } else if (const auto b = kv.find("box"); b != kv.end()) {
    const auto box = parse_box("box", b->second);
    p.box_x = box[0];
    p.box_y = box[1];
    have_box = true;
  }
  if (const auto it = kv.find("pbc"); it != kv.end()) {
    const auto v = split_ws(lower(it->second));
    if (v.size() != 3) throw InputError("", at(path, frame + 1) + ": pbc must have 3 flags (T/F)");
    p.periodic_x = v[0] == "t" || v[0] == "true" || v[0] == "1";
    p.periodic_y = v[1] == "t" || v[1] == "true" || v[1] == "1";
  }
  // Column layout: from Properties=name:type:count:..., else "name x y z r" / "x y z r".
  std::optional<Columns> cols;
  std::size_t width = 0;
  if (const auto it = kv.find("properties"); it != kv.end()) {
    const auto f = split_char(lower(it->second), ':');
    if (f.size() % 3 != 0) throw InputError("", at(path, frame + 1) + ": malformed Properties=");
    std::vector<std::string> names;
    for (std::size_t a = 0; a < f.size(); a += 3) {
      const int n = std::atoi(f[a + 2].c_str());
      if (n < 1) throw InputError("", at(path, frame + 1) + ": malformed Properties=");
      if (f[a] == "pos" && n == 3) {
        names.insert(names.end(), {"x", "y", "z"});
      } else {
        for (int c = 0; c < n; ++c) names.push_back(n == 1 ? f[a] : f[a] + std::to_string(c));
      }
    }
    cols = find_columns(names, at(path, frame + 1) + " (Properties)", false);
    width = names.size();
  }
  for (std::size_t q = 0; q < count; ++q) {
    const std::size_t line = frame + 2 + q;
    const auto f = split_ws(lines[line]);
    if (!cols) {
      const bool numeric_first = !f.empty() && is_number(f[0]);
      if (f.size() == 5) {
        cols = Columns{1, 2, 3, 4, false};
      } else if (f.size() == 4 && numeric_first) {
        cols = Columns{0, 1, 2, 3, false};
      } else {
        throw InputError("", at(path, line) + ": expected 'name x y z radius' (5 columns) or 'x y z radius', got " +
                                 std::to_string(f.size()) + " columns; missing radius?");
      }
      width = f.size();
    }
    if (f.size() != width)
      throw InputError("", at(path, line) + ": " + std::to_string(f.size()) + " columns, expected " + std::to_string(width));
    const std::string where = at(path, line);
    p.position.emplace_back(number(f[cols->x], where, "x"), number(f[cols->y], where, "y"), number(f[cols->z], where, "z"));
    const double s = number(f[cols->size], where, cols->diameter ? "diameter" : "radius");
    p.radius.push_back(cols->diameter ? 0.5 * s : s);
  }
  require_box(p, have_box, path, o, "Lattice=\"Lx 0 0 0 Ly 0 0 0 Lz\" (or box=LX,LY) in the comment line");
  finish(p, path, o);
  return out;
}

// --------------------------------------------------------------------------------------------------------------
LoadedPacking read_lammps(const fs::path& path, const ReadOptions& o) {
  const auto lines = read_lines(path);
  struct Snapshot {
    std::size_t atoms_line = 0, count = 0;
    std::array<double, 6> bounds{};
    std::array<bool, 2> periodic{true, true};
    bool have_count = false, have_box = false;
  };
  std::optional<Snapshot> last;
  Snapshot cur;
  std::size_t k = 0;
  while (k < lines.size()) {
    const std::string line = trim(lines[k]);
    if (line.empty()) {
      ++k;
      continue;
    }
    if (line.rfind("ITEM:", 0) != 0)
      throw InputError("", at(path, k) + ": expected an 'ITEM:' line of a LAMMPS dump, got '" + line.substr(0, 40) + "'");
    const std::string item = trim(line.substr(5));
    if (item.rfind("TIMESTEP", 0) == 0) {
      cur = Snapshot{};
      k += 2;
    } else if (item.rfind("NUMBER OF ATOMS", 0) == 0) {
      if (k + 1 >= lines.size()) throw InputError("", at(path, k) + ": truncated dump");
      const double n = number(lines[k + 1], at(path, k + 1), "number of atoms");
      if (n < 0.0 || n != std::floor(n)) throw InputError("", at(path, k + 1) + ": number of atoms must be an integer");
      cur.count = static_cast<std::size_t>(n);
      cur.have_count = true;
      k += 2;
    } else if (item.rfind("BOX BOUNDS", 0) == 0) {
      const auto flags = split_ws(item.substr(10));
      if (std::find(flags.begin(), flags.end(), "xy") != flags.end())
        throw InputError("", at(path, k) + ": triclinic boxes are not supported");
      if (flags.size() >= 2) {
        cur.periodic = {flags[0] == "pp", flags[1] == "pp"};
      }
      if (k + 3 >= lines.size()) throw InputError("", at(path, k) + ": truncated BOX BOUNDS");
      for (std::size_t a = 0; a < 3; ++a) {
        const auto v = split_ws(lines[k + 1 + a]);
        if (v.size() != 2) throw InputError("", at(path, k + 1 + a) + ": BOX BOUNDS lines must have 'lo hi'");
        cur.bounds[2 * a] = number(v[0], at(path, k + 1 + a), "box bound");
        cur.bounds[2 * a + 1] = number(v[1], at(path, k + 1 + a), "box bound");
      }
      cur.have_box = true;
      k += 4;
    } else if (item.rfind("ATOMS", 0) == 0) {
      if (!cur.have_count || !cur.have_box)
        throw InputError("", at(path, k) + ": ITEM: ATOMS before NUMBER OF ATOMS and BOX BOUNDS");
      cur.atoms_line = k;
      if (k + 1 + cur.count > lines.size())
        throw InputError("", at(path, k) + ": dump declares " + std::to_string(cur.count) + " atoms but the file ends after " +
                                 std::to_string(lines.size() - k - 1));
      last = cur;
      k += 1 + cur.count;
    } else {
      // Unknown ITEM (e.g. UNITS, TIME): skip its single value line.
      k += 2;
    }
  }
  if (!last) throw InputError("", path.string() + (lines.empty() ? ": empty file" : ": no ITEM: ATOMS section"));
  const Snapshot& s = *last;
  std::vector<std::string> names;
  for (auto& n : split_ws(trim(lines[s.atoms_line]).substr(11))) names.push_back(lower(n));
  const Columns c = find_columns(names, at(path, s.atoms_line), true);
  const auto id = column(names, {"id"});
  const bool scaled = names[c.x] == "xs";
  const double lx = s.bounds[1] - s.bounds[0], ly = s.bounds[3] - s.bounds[2], lz = s.bounds[5] - s.bounds[4];

  LoadedPacking out;
  out.format = Format::lammps;
  Packing& p = out.packing;
  p.box_x = lx;
  p.box_y = ly;
  p.periodic_x = s.periodic[0];
  p.periodic_y = s.periodic[1];
  std::vector<std::pair<double, std::size_t>> order;
  std::vector<Vec3> pos;
  std::vector<double> rad;
  for (std::size_t q = 0; q < s.count; ++q) {
    const std::size_t line = s.atoms_line + 1 + q;
    const auto f = split_ws(lines[line]);
    const std::string where = at(path, line);
    if (f.size() != names.size())
      throw InputError("", where + ": " + std::to_string(f.size()) + " columns, ITEM: ATOMS names " +
                               std::to_string(names.size()));
    double x = number(f[c.x], where, names[c.x]), y = number(f[c.y], where, names[c.y]),
           z = number(f[c.z], where, names[c.z]);
    if (scaled) {
      x *= lx;
      y *= ly;
      z = s.bounds[4] + z * lz;
    } else {
      x -= s.bounds[0];
      y -= s.bounds[2];
    }
    pos.emplace_back(x, y, z);
    const double sz = number(f[c.size], where, names[c.size]);
    rad.push_back(c.diameter ? 0.5 * sz : sz);
    order.emplace_back(id ? number(f[*id], where, "id") : static_cast<double>(q), q);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [key, q] : order) {
    p.position.push_back(pos[q]);
    p.radius.push_back(rad[q]);
  }
  finish(p, path, o);
  return out;
}

// --------------------------------------------------------------------------------------------------------------
LoadedPacking read_h5(const fs::path& path, const ReadOptions& o) {
  LoadedPacking out;
  out.format = Format::h5;
  Packing& p = out.packing;
  const std::string file = path.string();
  try {
    io::H5Reader r(path);
    if (r.has_attribute("/", schema::attr::format)) {
      const std::string f = r.attribute_string("/", schema::attr::format);
      if (f.rfind("adem-packing-", 0) != 0)
        throw InputError("", file + ": format attribute is '" + f + "', expected " + std::string(schema::format_name));
    }
    for (const char* ds : {schema::position, schema::radius})
      if (!r.exists(ds)) throw InputError("", file + ": missing dataset " + std::string(ds));
    const auto pd = r.dims(schema::position);
    if (pd.size() != 2 || pd[1] != 3) throw InputError("", file + ": /particles/position must be N×3");
    const std::size_t n = pd[0];
    const auto rd = r.dims(schema::radius);
    if (rd.size() != 1 || rd[0] != n)
      throw InputError("", file + ": /particles/radius must have N = " + std::to_string(n) + " entries");
    const auto x = r.read_doubles(schema::position);
    const auto rad = r.read_doubles(schema::radius);
    for (std::size_t k = 0; k < n; ++k) p.position.emplace_back(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
    p.radius = rad;
    const bool have_box = r.has_attribute("/", schema::attr::box_length_x) && r.has_attribute("/", schema::attr::box_length_y);
    if (have_box) {
      p.box_x = r.attribute_double("/", schema::attr::box_length_x);
      p.box_y = r.attribute_double("/", schema::attr::box_length_y);
    }
    require_box(p, have_box, path, o, "the box_length_x/y attributes");
    if (r.has_attribute("/", schema::attr::periodic_x)) p.periodic_x = r.attribute_int("/", schema::attr::periodic_x) != 0;
    if (r.has_attribute("/", schema::attr::periodic_y)) p.periodic_y = r.attribute_int("/", schema::attr::periodic_y) != 0;

    if (r.exists(schema::pairs)) {
      const auto cd = r.dims(schema::pairs);
      if (cd.size() != 2 || cd[1] != 2) throw InputError("", file + ": /contacts/pairs must be M×2");
      const std::size_t m = cd[0];
      auto need = [&](const std::string& ds, std::size_t cols) {
        if (!r.exists(ds)) throw InputError("", file + ": /contacts/pairs present but " + ds + " missing");
        const auto d = r.dims(ds);
        const bool ok = cols == 1 ? (d.size() == 1 && d[0] == m) : (d.size() == 2 && d[0] == m && d[1] == cols);
        if (!ok) throw InputError("", file + ": " + ds + " must have M = " + std::to_string(m) + " rows");
        return r.read_doubles(ds);
      };
      const auto pairs = r.read_ints(schema::pairs);
      const auto fn = need(schema::normal_force, 1);
      const auto ft = need(schema::tangential_force, 3);
      const auto ov = need(schema::overlap, 1);
      const auto cr = need(schema::contact_radius, 1);
      std::vector<Contact> contacts(m);
      for (std::size_t k = 0; k < m; ++k) {
        Contact& c = contacts[k];
        c.i = pairs[2 * k];
        c.j = pairs[2 * k + 1];
        c.normal_force = fn[k];
        c.tangential_force = Vec3(ft[3 * k], ft[3 * k + 1], ft[3 * k + 2]);
        c.overlap = ov[k];
        c.contact_radius = cr[k];
      }
      p.contacts = std::move(contacts);
    }
    if (r.has_attribute("/", schema::attr::config)) {
      const auto cfg = nlohmann::json::parse(r.attribute_string("/", schema::attr::config), nullptr, false);
      if (!cfg.is_discarded()) out.adhesion_parameter = adhesion_from_parameters(cfg);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("", file + ": cannot read as packing.h5: " + e.what());
  }
  finish(p, path, o);
  return out;
}

}  // namespace

Format parse_format(const std::string& key, const std::string& name) {
  const std::string n = lower(trim(name));
  if (n == "auto") return Format::automatic;
  if (n == "h5" || n == "hdf5") return Format::h5;
  if (n == "csv") return Format::csv;
  if (n == "xyz") return Format::xyz;
  if (n == "lammps" || n == "dump") return Format::lammps;
  if (n == "summary" || n == "json") return Format::summary;
  throw InputError(key, "must be auto, h5, csv, xyz, lammps or summary, got '" + name + "'");
}

const char* to_string(Format f) {
  switch (f) {
    case Format::h5: return "h5";
    case Format::csv: return "csv";
    case Format::xyz: return "xyz";
    case Format::lammps: return "lammps";
    case Format::summary: return "summary";
    default: return "auto";
  }
}

Format detect_format(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("", path.string() + ": cannot open the file");
  char sig[8] = {};
  in.read(sig, 8);
  if (in.gcount() == 8 && std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8)) return Format::h5;
  in.clear();
  in.seekg(0);
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t.rfind("ITEM:", 0) == 0) return Format::lammps;
    if (t[0] == '{') return Format::summary;
    if (std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      return Format::xyz;
    return Format::csv;
  }
  throw InputError("", path.string() + ": empty file");
}

LoadedPacking read_packing(const fs::path& path, const ReadOptions& o) {
  io::require_file("", path, "a packing file");
  const Format f = o.format == Format::automatic ? detect_format(path) : o.format;
  switch (f) {
    case Format::h5: return read_h5(path, o);
    case Format::csv: return read_csv(path, o);
    case Format::xyz: return read_xyz(path, o);
    case Format::lammps: return read_lammps(path, o);
    default: throw InputError("", path.string() + ": a run summary (JSON), not a packing");
  }
}

std::array<double, 2> parse_box(const std::string& key, const std::string& text) {
  std::string t = text;
  std::replace(t.begin(), t.end(), ' ', ',');
  std::vector<std::string> parts;
  for (const auto& s : split_char(t, ','))
    if (!s.empty()) parts.push_back(s);
  if (parts.size() != 2) throw InputError(key, "must be LX,LY (two lengths in m), got '" + text + "'");
  std::array<double, 2> b{};
  for (std::size_t a = 0; a < 2; ++a) {
    char* end = nullptr;
    b[a] = std::strtod(parts[a].c_str(), &end);
    if (end != parts[a].c_str() + parts[a].size() || !std::isfinite(b[a]) || !(b[a] > 0.0))
      throw InputError(key, "must be LX,LY with both lengths finite and > 0 [m], got '" + text + "'");
  }
  return b;
}

std::array<bool, 2> parse_periodic(const std::string& key, const std::string& text) {
  std::string t = lower(trim(text));
  t.erase(std::remove(t.begin(), t.end(), ' '), t.end());
  if (t == "xy" || t == "yx") return {true, true};
  if (t == "x") return {true, false};
  if (t == "y") return {false, true};
  if (t == "none" || t.empty()) return {false, false};
  throw InputError(key, "must be xy, x, y or none, got '" + text + "'");
}

}  // namespace adem::analysis
