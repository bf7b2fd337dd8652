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
// check_vlen_references reads the stored references of a variable-length string attribute or
// dataset (libhdf5's own read, through a conversion registered here that hands over the stored
// bytes unchanged and so never follows them), walks each collection they name from the file's
// bytes, before libhdf5 does, and throws InputError naming the file and the attribute or
// dataset where a step would not advance, leave its collection or the file, or where a
// reference names an object that is not there or is shorter than the reference says. The
// object index is the one that matters most: libhdf5 1.10.8's H5HG_read indexes its table of
// a collection's objects with it unchecked, and an attribute of a checkpoint whose index was
// 11 327 in a collection of 83 objects read whatever memory followed the table (a SEGV under
// ASan, a silent wrong read without it: tests/fuzz/regressions/h5/h5-vlen-attribute-index.h5).
//
// check_all_heaps walks every collection in the file instead, found by its header ("GCOL",
// version 1); it stays for the reads whose references cannot be read that way (a file with
// other than 8-byte addresses, more than 4M strings). It reads the whole file once; H5Reader
// does it once per open file.
// A header whose 3 reserved bytes are not zero (never written by libhdf5, but possible by
// chance in floating-point or compressed data) is refused only where its walk would not
// advance, the hang itself: a false match in data must not refuse a good file.
#include <cstdint>
#include <filesystem>
#include <string>

namespace lf {

// file, object: open HDF5 handles (hid_t; object an attribute or a dataset); `what` names it
// for the message, e.g. "dataset '/scene'". Returns false where the references could not be
// read, and nothing was checked (check_all_heaps is the fallback); true where they were
// checked, or there are none (not a variable-length string, no elements, never written).
bool check_vlen_references(std::int64_t file, std::int64_t object, const std::filesystem::path& path,
                           const std::string& what);

// file: an open HDF5 handle (for its size); `what` names the read for the message, e.g.
// "attribute 'names' of '/checkpoint'".
void check_all_heaps(std::int64_t file, const std::filesystem::path& path, const std::string& what);

}  // namespace lf
