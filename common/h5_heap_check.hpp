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
// not there or is shorter than the reference says.
//
// Attributes have no file offset that libhdf5 would give, so their references cannot be
// read (the same hang was met through a checkpoint's `names` attribute:
// tests/fuzz/regressions/h5/h5-timeout-attribute-names.h5). check_all_heaps walks every
// collection in the file instead, found by its header ("GCOL", version 1), before any
// variable-length attribute is read, and for datasets check_vlen_heap cannot locate (chunked
// or compact layout). It reads the whole file once; H5Reader does it once per open file.
// A header whose 3 reserved bytes are not zero (never written by libhdf5, but possible by
// chance in floating-point or compressed data) is refused only where its walk would not
// advance, the hang itself: a false match in data must not refuse a good file.
#include <cstdint>
#include <filesystem>
#include <string>

namespace lf {

// file, dataset: open HDF5 handles (hid_t); path and name are for the message.
// Returns false where the dataset could not be located, and nothing was checked.
bool check_vlen_heap(std::int64_t file, std::int64_t dataset, const std::filesystem::path& path,
                     const std::string& name);

// file: an open HDF5 handle (for its size); `what` names the read for the message, e.g.
// "attribute 'names' of '/checkpoint'".
void check_all_heaps(std::int64_t file, const std::filesystem::path& path, const std::string& what);

}  // namespace lf
