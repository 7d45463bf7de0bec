#include "world_bytes.hpp"

#include <fmt/format.h>

#include "disk_arrays.hpp"

namespace unjam {
namespace {

void put_contact(ByteWriter& out, const Contact& c) {
  out.put(c.a);
  out.put(c.b);
  for (double v :
       {c.nx, c.ny, c.ra, c.rb, c.ca, c.cb, c.gap, c.mu, c.inv_w_nn, c.inv_w_tt, c.rn, c.rt})
    out.put(v);
  out.put(c.status);
  out.put(c.slip);
  out.put(c.slip_total);
}

Contact get_contact(ByteReader& in, WorldBytesFormat format) {
  Contact c;
  c.a = in.get<std::int32_t>();
  c.b = in.get<std::int32_t>();
  for (double* v : {&c.nx, &c.ny, &c.ra, &c.rb, &c.ca, &c.cb, &c.gap, &c.mu, &c.inv_w_nn,
                    &c.inv_w_tt, &c.rn, &c.rt})
    *v = in.get<double>();
  c.status = in.get<ContactStatus>();
  if (c.status > ContactStatus::slide)
    throw ByteStreamError(
        fmt::format("world bytes: unknown contact status {}", static_cast<int>(c.status)));
  if (format == WorldBytesFormat::with_slip) {
    c.slip = in.get<double>();
    c.slip_total = in.get<double>();
  }
  return c;
}

// One contact's bytes: two int32, twelve doubles, one status byte, the two slips.
constexpr std::size_t contact_bytes(WorldBytesFormat format) {
  return 2 * 4 + 12 * 8 + 1 + (format == WorldBytesFormat::with_slip ? 2 * 8 : 0);
}

}  // namespace

void put_world(ByteWriter& out, const World& w) {
  out.put(w.box.length);
  out.put(w.gravity);
  out.put(w.tilt_deg);
  out.put<std::int64_t>(w.step);
  out.put(w.time);
  for (const auto& [name, array] : kDiskArrays) out.put_vector(w.disks.*array);
  out.put<std::uint64_t>(w.contacts.size());
  for (const Contact& c : w.contacts) put_contact(out, c);
}

World get_world(ByteReader& in, WorldBytesFormat format) {
  World w;
  w.box.length = in.get<double>();
  w.gravity = in.get<double>();
  w.tilt_deg = in.get<double>();
  w.step = in.get<std::int64_t>();
  w.time = in.get<double>();
  for (const auto& [name, array] : kDiskArrays) {
    w.disks.*array = in.get_vector<double>();
    if ((w.disks.*array).size() != w.disks.x.size())
      throw ByteStreamError(fmt::format("world bytes: {} values of {} for {} disks",
                                        (w.disks.*array).size(), name, w.disks.x.size()));
  }
  const std::uint64_t n = in.get<std::uint64_t>();
  if (n > in.remaining() / contact_bytes(format))
    throw ByteStreamError(
        fmt::format("world bytes: {} contacts do not fit the {} bytes left", n, in.remaining()));
  w.contacts.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) w.contacts.push_back(get_contact(in, format));
  return w;
}

}  // namespace unjam
