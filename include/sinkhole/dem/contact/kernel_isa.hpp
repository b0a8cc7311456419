#pragma once
// The instruction set the contact batch kernel (linear_batch.hpp) and the local damping pass
// (System::damp_components) run with. A build for the x86-64 baseline (the default: SSE2) also
// compiles them for AVX2 and for AVX-512 and picks, once per process, the widest the CPU runs;
// a build for a CPU that has those already (-march=native on an AVX-512 machine) holds its own
// code only. The variants contract no
// multiply-add (there is no FMA in SSE2): every variant gives the baseline's bits, so a default
// build's trajectories do not depend on the machine (tests/dem/test_linear_batch.cpp checks it).
// SINKHOLE_KERNEL_ISA=compiled|avx2|avx512 picks a variant by hand (A/B timing, tests).
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>

#include "../../core/error.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX512F__)
#define SINKHOLE_DEM_ISA_VARIANTS 1
#else
#define SINKHOLE_DEM_ISA_VARIANTS 0
#endif

namespace sinkhole::dem {

/// compiled: the build's own flags; avx2, avx512: the variants compiled beside it.
enum class KernelIsa { compiled, avx2, avx512 };

inline const char* kernel_isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::avx2: return "avx2";
    case KernelIsa::avx512: return "avx512";
    default: return "compiled";
  }
}

/// Whether this build holds variant `isa` and this CPU (and its OS) runs it.
inline bool kernel_isa_available(KernelIsa isa) {
  if (isa == KernelIsa::compiled) return true;
#if SINKHOLE_DEM_ISA_VARIANTS
#if defined(__AVX2__)
  if (isa == KernelIsa::avx2) return false;  // the build's own code is AVX2 already
#endif
  if (isa == KernelIsa::avx2) return __builtin_cpu_supports("avx2");
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
#else
  return false;
#endif
}

/// The variant named by `request` (SINKHOLE_KERNEL_ISA's value; empty or null: the widest
/// available). A name this build or CPU cannot run is an Error that says which can.
inline KernelIsa choose_kernel_isa(const char* request) {
  const KernelIsa all[] = {KernelIsa::avx512, KernelIsa::avx2, KernelIsa::compiled};
  std::string available;
  for (const KernelIsa isa : all)
    if (kernel_isa_available(isa)) available += std::string(available.empty() ? "" : ", ") + kernel_isa_name(isa);
  const std::string_view want = request ? request : "";
  for (const KernelIsa isa : all) {
    if (!want.empty() && want != kernel_isa_name(isa)) continue;
    if (kernel_isa_available(isa)) return isa;
    if (!want.empty())
      throw Error("SINKHOLE_KERNEL_ISA=" + std::string(want) + ": this build or CPU cannot run it (available: " +
                  available + ")");
  }
  throw Error("SINKHOLE_KERNEL_ISA=" + std::string(want) + " is not a kernel variant (compiled, avx2 or avx512; " +
              "available here: " + available + ")");
}

/// The variant this process runs: chosen at the first call (System's constructor makes it, so
/// that a bad SINKHOLE_KERNEL_ISA is reported before any step).
inline KernelIsa active_kernel_isa() {
  static const KernelIsa isa = choose_kernel_isa(std::getenv("SINKHOLE_KERNEL_ISA"));
  return isa;
}

}  // namespace sinkhole::dem

// SINKHOLE_DEM_ISA_VARIANTS_OF(name, body, compiled_attributes, variant_optimize...) defines
// name(KernelIsa isa, args...), which returns body(args...) -- an always-inline function or
// template -- compiled with the build's own flags (plus compiled_attributes) or, in a baseline
// build, for AVX2 or AVX-512 as `isa` says. The variants are compiled with
// optimize("fp-contract=off", variant_optimize...) (variant_optimize: the body's own optimize
// settings, which an inlined body must share) and never with `arch=`, so that small inline
// callees are still inlined into them.
#define SINKHOLE_DEM_ISA_COMPILED(name, body, compiled_attributes)                                                     \
  template <class... A>                                                                                                \
  __attribute__((noinline)) compiled_attributes static decltype(auto) name##_compiled(A&&... a) {                      \
    return body(std::forward<A>(a)...);                                                                                \
  }
#if SINKHOLE_DEM_ISA_VARIANTS
#define SINKHOLE_DEM_ISA_VARIANTS_OF(name, body, compiled_attributes, ...)                                             \
  SINKHOLE_DEM_ISA_COMPILED(name, body, compiled_attributes)                                                           \
  template <class... A>                                                                                                \
  __attribute__((noinline, target("avx2"), optimize("fp-contract=off" __VA_OPT__(, ) __VA_ARGS__))) static             \
      decltype(auto) name##_avx2(A&&... a) {                                                                           \
    return body(std::forward<A>(a)...);                                                                                \
  }                                                                                                                    \
  template <class... A>                                                                                                \
  __attribute__((noinline, target("avx512f,avx512dq,avx512vl,avx512bw"),                                               \
                 optimize("fp-contract=off" __VA_OPT__(, ) __VA_ARGS__))) static decltype(auto)                        \
      name##_avx512(A&&... a) {                                                                                        \
    return body(std::forward<A>(a)...);                                                                                \
  }                                                                                                                    \
  template <class... A>                                                                                                \
  static decltype(auto) name(::sinkhole::dem::KernelIsa isa, A&&... a) {                                               \
    if (isa == ::sinkhole::dem::KernelIsa::avx512) return name##_avx512(std::forward<A>(a)...);                        \
    if (isa == ::sinkhole::dem::KernelIsa::avx2) return name##_avx2(std::forward<A>(a)...);                            \
    return name##_compiled(std::forward<A>(a)...);                                                                     \
  }
#else
#define SINKHOLE_DEM_ISA_VARIANTS_OF(name, body, compiled_attributes, ...)                                             \
  SINKHOLE_DEM_ISA_COMPILED(name, body, compiled_attributes)                                                           \
  template <class... A>                                                                                                \
  static decltype(auto) name(::sinkhole::dem::KernelIsa, A&&... a) {                                                   \
    return name##_compiled(std::forward<A>(a)...);                                                                     \
  }
#endif
