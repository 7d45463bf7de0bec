// A World as bytes (byte_stream.hpp), bit-exact: box, gravity, tilt, step, time, every disk
// array and every contact field including the warm-start impulses and statuses. This is the
// checkpoint payload's first part; a resumed step from it equals the uninterrupted step.
#pragma once

#include "byte_stream.hpp"
#include "world.hpp"

namespace unjam {

void put_world(ByteWriter& out, const World& world);
// Throws ByteStreamError if the bytes end early or hold an impossible value.
World get_world(ByteReader& in);

}  // namespace unjam
