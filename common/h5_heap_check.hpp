#pragma once
// A guard in front of libhdf5's reads of variable-length strings.
//
// A variable-length string is stored as a reference (length, address of a global heap
// collection, object index) and its bytes in that collection. libhdf5 1.10 (Debian 12) parses
// a collection on first read by stepping from object to object; a damaged free-space object of
// size 0 makes that step zero, and H5Dread never returns (found by the h5 fuzz target, issue
// 17: tests/fuzz/regressions/h5/h5-timeout-scene-string.h5). A collection larger than the file,
// or an object running past its collection, reads outside its buffer.
//
// check_vlen_heap walks the collections a contiguous dataset refers to, from the file's bytes,
// before libhdf5 does, and throws InputError naming the file and dataset where a step would
// not advance, leave its collection or the file, or where a reference names an object that is
// not there or is shorter than the reference says. Datasets it cannot locate (chunked or
// compact layout, or files with other than 8-byte addresses and lengths) pass unchecked, as
// do attributes: libhdf5 gives no file offset for them.
#include <cstdint>
#include <filesystem>
#include <string>

namespace lf {

// file, dataset: open HDF5 handles (hid_t); path and name are for the message.
void check_vlen_heap(std::int64_t file, std::int64_t dataset, const std::filesystem::path& path,
                     const std::string& name);

}  // namespace lf
