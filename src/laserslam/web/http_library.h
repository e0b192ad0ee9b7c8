#pragma once

// cpp-httplib, for the files of this module (and their tests). It includes glibc's <resolv.h>,
// whose macro `_res` renames the parameters of that name in Eigen's product kernels, so Eigen
// is included first, before the macro exists.
#include <Eigen/Core>
#include <Eigen/Geometry>
// clang-format off: the order above matters.
#include <httplib.h>
// clang-format on
