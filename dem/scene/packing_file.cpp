#include "dem/scene/packing_file.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "dem/io/atomic_file.hpp"
#include "dem/io/h5.hpp"
#include "dem/io/packing_schema.hpp"

namespace adem::scene {

namespace schema = io::packing_schema;

namespace {

std::vector<double> flatten(const std::vector<Vec3>& v, const std::vector<std::size_t>& index) {
  std::vector<double> out;
  out.reserve(3 * index.size());
  for (std::size_t i : index)
    for (int k = 0; k < 3; ++k) out.push_back(v[i][k]);
  return out;
}

std::string xdmf(const std::string& h5name, std::size_t n) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"packing\" GridType=\"Uniform\">\n"
    << "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
    << "   <Geometry GeometryType=\"XYZ\">\n"
    << "    <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5name
    << ":" << schema::position << "</DataItem>\n   </Geometry>\n";
  auto attr = [&](const char* name, const char* path, bool vector) {
    x << "   <Attribute Name=\"" << name << "\" AttributeType=\"" << (vector ? "Vector" : "Scalar")
      << "\" Center=\"Node\">\n    <DataItem Dimensions=\"" << n << (vector ? " 3" : "")
      << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5name << ":" << path << "</DataItem>\n"
      << "   </Attribute>\n";
  };
  attr("radius", schema::radius, false);
  attr("velocity", schema::velocity, true);
  attr("angular_velocity", schema::angular_velocity, true);
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace

void write_packing(const std::filesystem::path& h5, const Deposition& run, const io::Provenance& prov) {
  const auto& p = run.particles();
  // Only released particles that have landed are part of the packing (all of them when the run converged).
  std::vector<std::size_t> index;
  std::vector<std::int64_t> new_id(p.size(), -1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.state[i] == core::State::active || p.state[i] == core::State::sleeping) {
      new_id[i] = static_cast<std::int64_t>(index.size());
      index.push_back(i);
    }
  const std::size_t n = index.size();
  std::vector<double> radius;
  for (std::size_t i : index) radius.push_back(p.radius[i]);

  const auto contacts = run.contacts();
  std::vector<std::int64_t> pairs;
  std::vector<double> fn, fne, ft, overlap, a, normal;
  for (const auto& c : contacts) {
    if (new_id[static_cast<std::size_t>(c.i)] < 0 || (c.j >= 0 && new_id[static_cast<std::size_t>(c.j)] < 0)) continue;
    pairs.push_back(new_id[static_cast<std::size_t>(c.i)]);
    pairs.push_back(c.j < 0 ? -1 : new_id[static_cast<std::size_t>(c.j)]);
    fn.push_back(c.normal_force);
    fne.push_back(c.elastic_normal_force);
    for (int k = 0; k < 3; ++k) ft.push_back(c.tangential_force[k]);
    for (int k = 0; k < 3; ++k) normal.push_back(c.normal[k]);
    overlap.push_back(c.overlap);
    a.push_back(c.contact_radius);
  }
  const std::size_t m = fn.size();

  io::H5Writer w(h5);
  w.dataset(schema::position, flatten(p.x, index), {n, 3});
  w.dataset(schema::velocity, flatten(p.v, index), {n, 3});
  w.dataset(schema::angular_velocity, flatten(p.w, index), {n, 3});
  w.dataset(schema::radius, radius, {n});
  w.dataset(schema::pairs, pairs, {m, 2});
  w.dataset(schema::normal_force, fn, {m});
  w.dataset(schema::elastic_normal_force, fne, {m});
  w.dataset(schema::tangential_force, ft, {m, 3});
  w.dataset(schema::overlap, overlap, {m});
  w.dataset(schema::contact_radius, a, {m});
  w.dataset(schema::normal, normal, {m, 3});
  const auto& cfg = run.config();
  w.attribute("/", schema::attr::format, std::string(schema::format_name));
  w.attribute("/", schema::attr::version, prov.version);
  w.attribute("/", schema::attr::git_revision, prov.git_revision);
  w.attribute("/", schema::attr::seed, cfg.run.seed);
  w.attribute("/", schema::attr::box_length_x, cfg.deposition.box_length);
  w.attribute("/", schema::attr::box_length_y, cfg.deposition.box_length);
  w.attribute("/", schema::attr::periodic_x, std::int64_t{1});
  w.attribute("/", schema::attr::periodic_y, std::int64_t{1});
  w.attribute("/", schema::attr::floor, std::string("z=0"));
  w.attribute("/", schema::attr::model, cfg.model);
  w.attribute("/", schema::attr::config, to_json(cfg).dump());
  w.attribute("/", schema::attr::normal_force_sign, std::string("positive = repulsive"));
  w.attribute("/", schema::attr::converged, std::int64_t{run.converged() ? 1 : 0});
  w.attribute("/", schema::attr::time, run.time());
  w.commit();

  std::filesystem::path xd = h5;
  xd.replace_extension(".xdmf");
  io::write_text_atomically(xd, xdmf(h5.filename().string(), n));
}

}  // namespace adem::scene
