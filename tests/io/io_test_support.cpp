#include "io_test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "box.hpp"
#include "rng.hpp"
#include "state_hash.hpp"

namespace unjam::test {
namespace {

Contact random_contact(Rng& rng, std::int32_t n_disks, int k) {
  Contact c;
  if (k % 4 == 3) {
    c.a = n_disks + static_cast<std::int32_t>(rng.below(kWallCount));
    c.b = static_cast<std::int32_t>(rng.below(n_disks));
  } else {
    c.a = static_cast<std::int32_t>(rng.below(n_disks - 1));
    c.b = c.a + 1 + static_cast<std::int32_t>(rng.below(n_disks - 1 - c.a));
  }
  const double angle = rng.uniform(0.0, 6.283185307179586);
  c.nx = std::cos(angle);
  c.ny = std::sin(angle);
  c.ra = rng.uniform(1e-3, 1.5e-3);
  c.rb = rng.uniform(1e-3, 1.5e-3);
  c.ca = rng.uniform(1e4, 2e4);
  c.cb = rng.uniform(1e4, 2e4);
  c.gap = rng.uniform(-1e-6, 1e-4);
  c.mu = 0.5;
  c.inv_w_nn = rng.uniform(1e-3, 1e-2);
  c.inv_w_tt = rng.uniform(1e-3, 1e-2);
  c.status = static_cast<ContactStatus>(rng.below(3));
  c.rn = c.status == ContactStatus::open ? 0.0 : rng.uniform(0.0, 1e-5);
  c.rt = c.status == ContactStatus::slide ? -c.mu * c.rn : rng.uniform(-0.4, 0.4) * c.rn;
  if (k == 1) c.rt = -0.0;
  if (k == 2) c.gap = std::numeric_limits<double>::denorm_min();
  // Slips from k, not the generator (the other fields stay those of the seed): 0.1 is not
  // exactly representable, a subnormal at k = 3.
  c.slip = k == 3 ? std::numeric_limits<double>::denorm_min() : 0.1 * k * 1e-6;
  c.slip_total = c.slip + 0.1 * 1e-6;
  return c;
}

}  // namespace

World make_test_world(std::uint64_t seed, int n_disks, int n_contacts) {
  Rng rng(seed);
  World w;
  const double r = 1.25e-3;
  const int per_row = 20;
  w.box.length = 2 * r * per_row;
  for (int i = 0; i < n_disks; ++i) {
    const Vec2 centre{(i % per_row + 0.5) * 2 * r + rng.uniform(-0.1, 0.1) * r,
                      (i / per_row + 0.5) * 2 * r + rng.uniform(-0.1, 0.1) * r};
    // Radii up to 0.9 r against centres 1.8 r apart at least: no overlap (check_world).
    w.disks.add(centre, r * rng.uniform(0.7, 0.9), 2600.0);
    w.disks.vx.back() = rng.uniform(-0.1, 0.1);
    w.disks.vy.back() = rng.uniform(-0.1, 0.1);
    w.disks.w.back() = rng.uniform(-10.0, 10.0);
    w.disks.phi.back() = rng.uniform(-3.0, 3.0);
  }
  if (n_disks > 0) w.disks.vx[0] = -0.0;
  for (int k = 0; k < n_contacts; ++k) w.contacts.push_back(random_contact(rng, n_disks, k));
  // Sorted by (a, b) and each pair once, as detection makes them (check_world).
  std::stable_sort(w.contacts.begin(), w.contacts.end(), pair_less);
  w.contacts.erase(
      std::unique(w.contacts.begin(), w.contacts.end(),
                  [](const Contact& p, const Contact& q) { return p.a == q.a && p.b == q.b; }),
      w.contacts.end());
  w.gravity = 9.81;
  w.tilt_deg = 0.1;  // not exactly representable: a decimal-text round trip would show it
  w.step = 123456789012LL;
  w.time = 24.691357802400002;
  return w;
}

ContactProblem make_test_problem(std::uint64_t seed, int n_bodies, int n_contacts) {
  Rng rng(seed);
  ContactProblem p;
  p.h = 2e-4;
  for (int i = 0; i < n_bodies; ++i)
    p.bodies.push_back(
        {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-9.0, 9.0), rng.uniform()});
  for (int k = 0; k < kWallCount; ++k) p.bodies.push_back(BodyVelocity{});
  for (int k = 0; k < n_contacts; ++k) p.contacts.push_back(random_contact(rng, n_bodies, k));
  return p;
}

std::uint64_t hash_world(const World& w) {
  StateHash h;
  const Disks& d = w.disks;
  for (const auto* a : {&d.x, &d.y, &d.phi, &d.vx, &d.vy, &d.w, &d.r, &d.m, &d.inv_m, &d.inv_i})
    h.add(std::span<const double>(*a));
  h.add(w.box.length);
  h.add(w.gravity);
  h.add(w.tilt_deg);
  const std::int64_t step = w.step;
  h.add(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(&step), sizeof step));
  h.add(w.time);
  for (const Contact& c : w.contacts) {
    const std::int32_t ab[2] = {c.a, c.b};
    h.add(std::span<const std::int32_t>(ab));
    const double v[14] = {c.nx, c.ny,       c.ra,       c.rb, c.ca, c.cb,   c.gap,
                          c.mu, c.inv_w_nn, c.inv_w_tt, c.rn, c.rt, c.slip, c.slip_total};
    h.add(std::span<const double>(v));
    const std::uint8_t s = static_cast<std::uint8_t>(c.status);
    h.add(std::span<const std::uint8_t>(&s, 1));
  }
  return h.value();
}

std::uint64_t hash_problem(const ContactProblem& p) {
  World as_world;  // reuse the contact part of hash_world
  as_world.contacts = p.contacts;
  StateHash h;
  h.add(p.h);
  for (const BodyVelocity& b : p.bodies) {
    const double v[4] = {b.vx, b.vy, b.w, b.inv_m};
    h.add(std::span<const double>(v));
  }
  const std::uint64_t contacts = hash_world(as_world);
  h.add(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(&contacts), 8));
  return h.value();
}

ScratchDir::ScratchDir(const std::string& name)
    : path_(std::filesystem::temp_directory_path() /
            ("unjam_io_" + name + "_" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                               std::filesystem::perm_options::add, ignored);
  std::filesystem::remove_all(path_, ignored);
}

int run_python_check(const std::string& script, const std::string& args) {
  const std::string command =
      "/usr/bin/python3 " + std::string(UNJAM_IO_TEST_DIR) + "/" + script + " " + args;
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace unjam::test
