// A World as bytes (byte_stream.hpp), bit-exact: box, gravity, tilt, step, time, every disk
// array and every contact field including the warm-start impulses and statuses and the
// accumulated slips (contact_slip.hpp), in that order per contact. This is the
// checkpoint payload's first part; a resumed step from it equals the uninterrupted step.
#pragma once

#include "byte_stream.hpp"
#include "world.hpp"

namespace unjam {

// The contact layout: checkpoints of format version 1 were written before the slips existed.
enum class WorldBytesFormat { without_slip, with_slip };

// Writes the current layout (with_slip).
void put_world(ByteWriter& out, const World& world);
// Throws ByteStreamError if the bytes end early or hold an impossible value. Without the slips,
// every contact's slips are 0 (they count from the load).
World get_world(ByteReader& in, WorldBytesFormat format = WorldBytesFormat::with_slip);

}  // namespace unjam
