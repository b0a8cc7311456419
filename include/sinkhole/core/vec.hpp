#pragma once
// Vec<Dim>: a fixed-size Eigen column vector, the geometric type of every Dim-templated class.
#include <Eigen/Core>

namespace sinkhole {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
inline constexpr bool valid_dimension = (Dim == 2 || Dim == 3);

}  // namespace sinkhole
