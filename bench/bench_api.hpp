// bench/bench_api.hpp: parts of the fracture API the benchmarks use only when
// they exist, so bench/ keeps building while src/fracture changes.
#pragma once
#include <utility>

namespace bench_api {
namespace detail {
// fracture_naive_volumes is found by argument-dependent lookup (namespace
// crackkit) when the call is instantiated; without it the second overload wins.
template <class M, class P, class L>
auto naive(const M& m, const P& p, const L& l, int) -> decltype(fracture_naive_volumes(m, p, l), bool()) {
  auto volumes = fracture_naive_volumes(m, p, l);
  (void)volumes;
  return true;
}
template <class M, class P, class L>
bool naive(const M&, const P&, const L&, long) {
  return false;
}
}  // namespace detail

// Runs the naive per-volume baseline (crackkit::fracture_naive_volumes) on the
// placed pattern; false when the API does not have it (nothing was run).
template <class M, class P, class L>
bool run_naive(const M& target, const P& pattern, const L& placement) {
  return detail::naive(target, pattern, placement, 0);
}
// Asks fracture() for its reference split (FractureOptions::Split::Corefine,
// the per-volume corefinement the one-pass split replaced) where the options
// have one; false otherwise (opt unchanged).
template <class O>
bool use_reference_split(O& opt) {
  if constexpr (requires { opt.split = O::Split::Corefine; }) {
    opt.split = O::Split::Corefine;
    return true;
  } else {
    return false;
  }
}
}  // namespace bench_api
