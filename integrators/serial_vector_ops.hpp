// The serial vector's arithmetic, compiled with this project. Debian's
// SUNDIALS 6.4.1 packages are built without optimisation (their
// N_VLinearSum_Serial keeps every local on the stack: objdump shows -O0
// code), and on a 10-state system those vector kernels are most of an
// integrator's time. SUNDIALS lets a vector carry its own operations table,
// so this unit puts optimised kernels into a serial vector's table; the
// vectors the integrators clone from it inherit them.
//
// Every kernel does the arithmetic of SUNDIALS 6.4.1's nvector_serial.c
// (BSD-3-Clause, Copyright (c) 2002-2022, Lawrence Livermore National
// Security and Southern Methodist University) in the same order, special
// cases included, so results are bit-for-bit those of the library's own
// kernels (tests/integrators/serial_vector_ops_test.cpp checks each). The
// constructors, clones and local reductions stay the library's.
#pragma once

#include <sundials/sundials_nvector.h>

namespace gaitlab::sundials_handles {

// Replaces v's arithmetic operations (a serial vector's) with the compiled
// kernels; fused and vector-array operations are switched on with them.
void use_compiled_serial_ops(N_Vector v);

}  // namespace gaitlab::sundials_handles
