#pragma once
// Facts about the machine that size limits are stated against.
namespace lf {

// Physical memory in bytes, or 0 where the system does not say.
double physical_memory_bytes();

}  // namespace lf
