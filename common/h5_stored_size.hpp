#pragma once
// A guard in front of libhdf5's reads of numbers and fixed-length strings.
//
// Two kinds of damage make libhdf5 1.10's H5Dread copy past its buffers (found by the h5 fuzz
// target, bench/results/fuzz.md): a number of a damaged size (a float of 51 208 bytes,
// tests/fuzz/regressions/h5/h5-float-size.h5), and a compact or contiguous dataset whose stored
// bytes are fewer than its shape needs (a compact dataset of 3 doubles in 0 bytes,
// h5-compact-short.h5). check_stored_size throws InputError, naming the file and dataset, for
// numbers stored in other than 1 to 8 bytes (this program writes and reads no others) and for
// such a short dataset. A chunked dataset is checked by its filters.
//
// Except that libhdf5 1.10.8's Fletcher32 filter does not check that a chunk holds its 4-byte
// checksum (a chunk record of 1 byte made it read far past the buffer:
// h5-fletcher32-short-chunk.h5). check_checksummed_chunks looks up every allocated chunk of a
// dataset that carries the filter and refuses one of under 4 bytes, and a pipeline where the
// filter is not the last written. A lookup costs about 45 us (libhdf5's B-tree; a 393 MB narrow
// run file has 40 000 chunks), so H5Reader does it once per dataset, when it first reads it.
#include <cstdint>
#include <filesystem>
#include <string>

namespace lf {

// dataset: an open HDF5 handle (hid_t); path and name are for the message.
void check_stored_size(std::int64_t dataset, const std::filesystem::path& path, const std::string& name);
void check_checksummed_chunks(std::int64_t dataset, const std::filesystem::path& path, const std::string& name);

}  // namespace lf
