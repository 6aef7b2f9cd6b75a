#include "dem/io/checkpoint.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "dem/common/error.hpp"
#include "dem/io/atomic_file.hpp"

namespace adem::io {

namespace {

// 2: the energy counters; 3: rigid flights; 4: the contact-radius root in the contact history, the wake
// statistics. Version 3 is still read (its records without the root, which then starts from the closed form;
// the wake statistics count from the resume).
constexpr char magic[8] = {'A', 'D', 'E', 'M', 'C', 'K', 'P', '4'};
constexpr char magic_v3[8] = {'A', 'D', 'E', 'M', 'C', 'K', 'P', '3'};

// The contact record as version 3 stored it.
struct ContactRecordV3 {
  struct {
    bool in_contact;
    Vec3 sliding_spring, rolling_spring;
    double twisting_angle;
  } history;
  Vec3 force_ref;
  std::uint32_t ref_epoch;

  core::ContactRecord upgraded() const {
    core::ContactRecord r;
    r.history.in_contact = history.in_contact;
    r.history.sliding_spring = history.sliding_spring;
    r.history.rolling_spring = history.rolling_spring;
    r.history.twisting_angle = history.twisting_angle;
    r.force_ref = force_ref;
    r.ref_epoch = ref_epoch;
    return r;
  }
};
static_assert(sizeof(ContactRecordV3) == 96, "the version-3 record layout (x86-64)");

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::istream& in, T& v) {
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
}
template <class T>
void put_vec(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get_vec(std::istream& in, std::vector<T>& v) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > (std::uint64_t{1} << 36)) throw std::runtime_error("corrupt checkpoint");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
void put_str(std::ostream& o, const std::string& s) {
  put(o, static_cast<std::uint64_t>(s.size()));
  o.write(s.data(), static_cast<std::streamsize>(s.size()));
}
std::string get_str(std::istream& in) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > (std::uint64_t{1} << 30)) throw std::runtime_error("corrupt checkpoint");
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  return s;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  write_atomically(file, [&](std::ostream& o) {
    o.write(magic, sizeof magic);
    put_str(o, c.scene);
    put(o, c.time);
    put(o, c.next_release_time);
    put(o, c.next_release);
    put(o, c.quiet_all);
    put(o, c.stats);
    put(o, c.energy);
    put_str(o, c.rng);
    put_vec(o, c.x);
    put_vec(o, c.v);
    put_vec(o, c.w);
    put_vec(o, c.f);
    put_vec(o, c.t);
    put_vec(o, c.state);
    put_vec(o, c.flight_x0);
    put_vec(o, c.flight_v0);
    put_vec(o, c.flight_t0);
    put_vec(o, c.quiet_time);
    put_vec(o, c.sleep_epoch);
    put(o, static_cast<std::uint64_t>(c.pairs.size()));
    for (const auto& [key, rec] : c.pairs) {
      put(o, key);
      put(o, rec);
    }
    put_vec(o, c.floor);
    put_vec(o, c.damping);
    put(o, c.wake);
    put_vec(o, c.wake_x);
    put_vec(o, c.woken);
  });
}

Checkpoint read_checkpoint(const std::filesystem::path& file,
                           const std::function<std::string(const std::string&)>& mismatch) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("resume", "cannot read the checkpoint " + file.string());
  char m[8];
  in.read(m, sizeof m);
  const bool v3 = in && std::equal(m, m + 8, magic_v3);
  if (!in || !(v3 || std::equal(m, m + 8, magic)))
    throw InputError("resume", file.string() + " is not an adem checkpoint");
  auto get_record = [&](core::ContactRecord& r) {
    if (!v3) return get(in, r);
    ContactRecordV3 old{};
    get(in, old);
    r = old.upgraded();
  };
  Checkpoint c;
  c.scene = get_str(in);
  if (const std::string differs = mismatch(c.scene); !differs.empty())
    throw InputError("resume", "the checkpoint " + file.string() + " belongs to a different scene: " + differs);
  get(in, c.time);
  get(in, c.next_release_time);
  get(in, c.next_release);
  get(in, c.quiet_all);
  get(in, c.stats);
  get(in, c.energy);
  c.rng = get_str(in);
  get_vec(in, c.x);
  get_vec(in, c.v);
  get_vec(in, c.w);
  get_vec(in, c.f);
  get_vec(in, c.t);
  get_vec(in, c.state);
  get_vec(in, c.flight_x0);
  get_vec(in, c.flight_v0);
  get_vec(in, c.flight_t0);
  get_vec(in, c.quiet_time);
  get_vec(in, c.sleep_epoch);
  std::uint64_t n = 0;
  get(in, n);
  if (n > (std::uint64_t{1} << 36)) throw std::runtime_error("corrupt checkpoint");
  for (std::uint64_t k = 0; k < n && in; ++k) {
    std::uint64_t key = 0;
    get(in, key);
    core::ContactRecord rec;
    get_record(rec);
    c.pairs.emplace_back(key, rec);
  }
  if (v3) {
    std::vector<ContactRecordV3> floor;
    get_vec(in, floor);
    for (const auto& r : floor) c.floor.push_back(r.upgraded());
  } else {
    get_vec(in, c.floor);
  }
  get_vec(in, c.damping);
  c.has_wake_stats = !v3;
  if (!v3) {
    get(in, c.wake);
    get_vec(in, c.wake_x);
    get_vec(in, c.woken);
  }
  if (!in) throw InputError("resume", "the checkpoint " + file.string() + " is truncated");
  return c;
}

}  // namespace adem::io
