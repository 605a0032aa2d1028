// What machine a result came from: float results of a training run differ between CPUs, so every
// report names the CPU model beside the thread count.
#pragma once

#include <string>

namespace sinav {

// The CPU's model name from /proc/cpuinfo ("AMD EPYC", "Intel(R) Xeon(R) ..."), or "unknown CPU".
std::string cpu_model();

// "CPU MODEL, N hardware threads".
std::string describe_machine();

}  // namespace sinav
