#pragma once
// A file's metadata read by libhdf5 in a child process before this process reads it.
//
// libhdf5 1.10.8 (Debian 12) crashes on some damaged metadata before any of this program's
// code sees a value: a group's v2 B-tree address changed by one byte makes its metadata
// accumulator copy from an address that wraps past 2^64 (SIGSEGV; found by the h5 fuzz target:
// tests/fuzz/regressions/h5/h5-btree2-address-accum-read.h5). It cannot be refused from the
// file's bytes without re-implementing libhdf5's parser, and a damaged run file must be
// refused, not crash the program that was asked to resume or analyse it. (A second input first
// put here, a heap read that valgrind showed landing in freed memory, proved to be a damaged
// object index, which is now refused before libhdf5 follows it: h5_heap_check.hpp.)
//
// probe_in_child starts a child process (a fork in a process of one thread; else a fresh copy
// of this program, since a fork of a threaded one could inherit libhdf5's lock held by another
// thread). The child opens the file, visits every object and link (group by group, one link at
// a time, going past a link libhdf5 cannot follow), opens every
// dataset (its type, shape, filters and chunk records) and reads every attribute and every
// dataset of up to kProbeReadBytes, then exits. It runs under an address-space limit (what it
// inherited plus 1 GiB; not under a sanitizer), so a damaged size that makes libhdf5 allocate
// gigabytes fails at once there. (It did all this twice, with a close and a
// reopen between, while a crash at a third open was taken for a use-after-free of a closed
// file's state; that crash was the unchecked heap index above, and one pass takes a third less
// time: 0.108 s against 0.159 s for a 393 MB run file.) It reads nothing that this program's own checks refuse
// (check_stored_size, check_vlen_references, check_all_heaps): those refusals are the parent's to
// make, where a resume may still fall back to an earlier checkpoint. If the child is killed by a
// signal, exits otherwise than cleanly, or runs past its time, the parent throws InputError
// naming the file and what stopped the child; killed from outside (SIGKILL, SIGHUP, SIGINT,
// SIGTERM: the OOM killer, a closed terminal) it is no verdict on the file, and the parent
// throws RunError. The child ignores SIGINT and SIGTERM, which are the parent's to handle. No
// value read in the child is used.
//
// The probe runs once per file and version (device, inode, size, modification and change
// times, a hash of the first and last 64 KiB) in a process; a file that the program writes is
// probed again when next opened. The child looks up the chunk records
// (check_checksummed_chunks, h5_stored_size.hpp) of the datasets it reads; H5Reader looks up
// those of every other dataset when it first reads it.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lf {

inline constexpr std::size_t kProbeReadBytes = std::size_t{1} << 20;

// What the child found that the parent must refuse when it reads it: the datasets whose chunk
// records check_checksummed_chunks refused (absolute path -> message). The walk goes on past
// them, so a resume can still read the rest.
struct ProbeResult {
  std::map<std::string, std::string> refused;
};

// Throws InputError as above; returns when the child finished (with nothing refused when the
// file is not one libhdf5 opens: the caller's own open says so).
ProbeResult probe_in_child(const std::filesystem::path& path);

// For tests: the objects the child's walk opens (or tries to: a link is followed whether or not
// its object then opens), in order ("/group/dataset"), walked in THIS process (so only for
// files that do not crash libhdf5).
std::vector<std::string> probe_walk_names(const std::filesystem::path& path);

}  // namespace lf
