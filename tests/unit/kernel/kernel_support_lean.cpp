// What every generated kernel includes does not pull in the elementary
// functions (a sphere kernel carries no transcendental code): this file
// fails to compile if it does.
#include "csg/dual.hpp"
#include "csg/kernel_support.hpp"
#include "csg/kernel_support8.hpp"

#ifdef CSG_IA_LIBM_ULPS
#error "the kernels' common headers include csg/interval/elementary.hpp"
#endif
