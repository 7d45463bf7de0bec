// `unjam convert --rehash FILE`: gives a file written without unjam's header (hdf5_header.hpp)
// the header, after validating it as every reader does (the per-dataset checksums, check_world
// or the contact problem's checks). The one place libhdf5 parses bytes that were not checked
// first: the user asks for it, for a file they trust, once.
#pragma once

#include <filesystem>

namespace unjam {

enum class RehashOutcome {
  rehashed,       // a snapshot, pile or contact problem without the header, now rewritten with it
  already_valid,  // the header was there and valid: the file is unchanged
};

// Throws IoError (one line naming the file) if the file is not an unjam snapshot or contact
// problem, fails validation, or has a header that does not match (a corrupted file is never
// re-blessed). The rewrite is atomic and gives the same contents bit for bit.
RehashOutcome rehash_hdf5_file(const std::filesystem::path& path);

}  // namespace unjam
