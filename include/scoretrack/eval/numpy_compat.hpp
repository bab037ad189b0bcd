#pragma once
// The few numpy operations whose exact floating-point results the devkit's numbers depend on.
#include <cstddef>
#include <span>
#include <vector>

namespace scoretrack::eval::numpy {

// numpy's pairwise summation (add.reduce over a contiguous float64 array).
double sum(std::span<const double> a);
// numpy.mean of float64 values: sum / n.
double mean(std::span<const double> a);
// numpy.nanmean / nansum: NaN entries dropped (nanmean of no value: NaN; nansum of none: 0).
double nanmean(std::span<const double> a);
double nansum(std::span<const double> a);
// numpy.linspace(start, stop, num) (endpoint included).
std::vector<double> linspace(double start, double stop, std::size_t num);
// numpy.round(x, decimals) for float64.
double round(double x, int decimals);
// numpy.interp(x, xp, fp, right=right) with the default left = fp[0]; xp strictly increasing.
double interp(double x, std::span<const double> xp, std::span<const double> fp, double right);

}  // namespace scoretrack::eval::numpy
