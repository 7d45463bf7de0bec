// Shared by the io tests: worlds and contact problems with every field set, hashes of them
// computed here field by field with StateHash (independently of the io code), scratch dirs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "contact_problem.hpp"
#include "world.hpp"

namespace unjam::test {

// n disks on a jittered lattice in a box of length 40 r̄, random velocities, plus contacts:
// disk–disk pairs (a < b) and wall contacts (a = N + w) with random frames, impulses and
// statuses. Some values are the awkward ones for bit-exactness: −0, subnormals, 0.1.
World make_test_world(std::uint64_t seed, int n_disks, int n_contacts);
ContactProblem make_test_problem(std::uint64_t seed, int n_bodies, int n_contacts);

std::uint64_t hash_world(const World& world);
std::uint64_t hash_problem(const ContactProblem& problem);

// An empty directory of its own for one test (name and process id), removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& file) const { return path_ / file; }

 private:
  std::filesystem::path path_;
};

// Runs /usr/bin/python3 on tests/io/<script> with `args`; returns its exit status.
int run_python_check(const std::string& script, const std::string& args);

}  // namespace unjam::test
