#include "integrators/serial_vector_ops.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

#include <cstring>
#include <random>
#include <sundials/sundials_context.hpp>
#include <vector>

namespace gaitlab::sundials_handles {
namespace {

// Every compiled kernel against the library's own, bit for bit: the same
// operation on the same bits, once through a vector with SUNDIALS' table
// and once through one with ours. Equality is exact because the kernels
// promise the library's expressions in the library's order; a kernel that
// reassociated a sum or merged c (x + y) into c x + c y would fail here.
// The scalars cover every branch of the library's case analysis (1, -1,
// a == b, a == -b, the general case) and the operands every aliasing it
// tests (z == x, z == y).
class SerialVectorOps : public ::testing::Test {
 protected:
  static constexpr sunindextype kLength = 10;
  static constexpr std::size_t kVectors = 10;

  struct Side {
    std::vector<N_Vector> v;
  };

  void SetUp() override {
    for (std::size_t i = 0; i < kVectors; ++i) {
      N_Vector library = N_VNew_Serial(kLength, context_);
      N_VEnableFusedOps_Serial(library, SUNTRUE);
      N_Vector compiled = N_VClone(library);
      use_compiled_serial_ops(compiled);
      library_.v.push_back(library);
      compiled_.v.push_back(compiled);
    }
    reset();
  }
  // The same random operands on both sides (the in-place cases overwrite
  // them); one zero entry exercises the masks and the tests.
  void reset() {
    std::mt19937_64 rng(20261221);
    std::uniform_real_distribution<double> value(-3.0, 3.0);
    for (std::size_t i = 0; i < kVectors; ++i) {
      for (sunindextype k = 0; k < kLength; ++k) {
        const double x = k == 3 && i == 2 ? 0.0 : value(rng);
        NV_Ith_S(library_.v[i], k) = NV_Ith_S(compiled_.v[i], k) = x;
      }
    }
  }
  void TearDown() override {
    for (N_Vector v : library_.v) N_VDestroy(v);
    for (N_Vector v : compiled_.v) N_VDestroy(v);
  }

  // The two sides' vectors hold the same bits.
  void expect_same(const char* what) const {
    for (std::size_t i = 0; i < kVectors; ++i) {
      EXPECT_EQ(0, std::memcmp(N_VGetArrayPointer(library_.v[i]),
                               N_VGetArrayPointer(compiled_.v[i]), kLength * sizeof(double)))
          << what << ": vector " << i;
    }
  }
  // Runs op on each side's vectors; a returned value must match too.
  template <typename Op>
  void both(const char* what, Op op) {
    const auto a = op(library_);
    const auto b = op(compiled_);
    EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a)) << what << ": returned value";
    expect_same(what);
  }

  sundials::Context context_;
  Side library_, compiled_;
};

const double kScalars[] = {1.0, -1.0, 0.75, -0.75, 2.5, 0.0};

TEST_F(SerialVectorOps, LinearSumMatchesTheLibraryInEveryCase) {
  for (double a : kScalars) {
    for (double b : kScalars) {
      // z distinct, z == y (axpy), z == x.
      for (int out : {2, 1, 0}) {
        both("linear sum", [&](Side& s) {
          N_VLinearSum(a, s.v[0], b, s.v[1], s.v[static_cast<std::size_t>(out)]);
          return 0;
        });
        reset();
      }
    }
  }
}

TEST_F(SerialVectorOps, ElementwiseOperationsMatchTheLibrary) {
  for (double c : kScalars) {
    both("scale", [&](Side& s) {
      N_VScale(c, s.v[0], s.v[3]);
      return 0;
    });
    both("scale in place", [&](Side& s) {
      N_VScale(c, s.v[4], s.v[4]);
      return 0;
    });
    both("const", [&](Side& s) {
      N_VConst(c, s.v[5]);
      return 0;
    });
    both("add const", [&](Side& s) {
      N_VAddConst(s.v[1], c, s.v[6]);
      return 0;
    });
  }
  both("prod", [](Side& s) {
    N_VProd(s.v[0], s.v[1], s.v[3]);
    return 0;
  });
  both("div", [](Side& s) {
    N_VDiv(s.v[0], s.v[1], s.v[3]);
    return 0;
  });
  both("abs", [](Side& s) {
    N_VAbs(s.v[0], s.v[3]);
    return 0;
  });
  both("inv", [](Side& s) {
    N_VInv(s.v[1], s.v[3]);
    return 0;
  });
}

TEST_F(SerialVectorOps, ReductionsMatchTheLibrary) {
  both("dot", [](Side& s) { return N_VDotProd(s.v[0], s.v[1]); });
  both("max norm", [](Side& s) { return N_VMaxNorm(s.v[0]); });
  both("min", [](Side& s) { return N_VMin(s.v[0]); });
  both("wrms", [](Side& s) { return N_VWrmsNorm(s.v[0], s.v[1]); });
  both("wrms mask", [](Side& s) { return N_VWrmsNormMask(s.v[0], s.v[1], s.v[2]); });
  both("wsqrsum", [](Side& s) { return N_VWSqrSumLocal(s.v[0], s.v[1]); });
  both("wsqrsum mask", [](Side& s) { return N_VWSqrSumMaskLocal(s.v[0], s.v[1], s.v[2]); });
}

TEST_F(SerialVectorOps, FusedOperationsMatchTheLibrary) {
  const std::vector<double> c = {1.0, -0.75, 2.5, 0.3, -1.0, 0.1};
  for (int count = 1; count <= 5; ++count) {
    // z distinct; z == X[0] with c0 == 1 and with c0 != 1.
    for (int variant = 0; variant < 3; ++variant) {
      std::vector<double> cc(c.begin(), c.end());
      if (variant == 2) cc[0] = 0.5;
      both("linear combination", [&](Side& s) {
        std::vector<N_Vector> x(s.v.begin(), s.v.begin() + count);
        return N_VLinearCombination(count, cc.data(), x.data(), variant == 0 ? s.v[6] : s.v[0]);
      });
      reset();
    }
    // Z == Y (in place) and Z distinct (the last vectors).
    for (bool in_place : {false, true}) {
      both("scale add multi", [&](Side& s) {
        std::vector<N_Vector> y(s.v.begin() + 1, s.v.begin() + 1 + count);
        std::vector<N_Vector> z(s.v.end() - count, s.v.end());
        std::vector<double> a(c.begin(), c.begin() + count);
        return N_VScaleAddMulti(count, a.data(), s.v[0], y.data(), in_place ? y.data() : z.data());
      });
      reset();
    }
    std::vector<double> dots_library(static_cast<std::size_t>(count));
    std::vector<double> dots_compiled(static_cast<std::size_t>(count));
    N_VDotProdMulti(count, library_.v[0], library_.v.data() + 1, dots_library.data());
    N_VDotProdMulti(count, compiled_.v[0], compiled_.v.data() + 1, dots_compiled.data());
    EXPECT_EQ(dots_library, dots_compiled) << "dot multi, " << count;
  }
}

TEST_F(SerialVectorOps, VectorArrayOperationsMatchTheLibrary) {
  // Arrays of `count` vectors: X = v[0..], Y = v[count..], Z the rest or
  // an alias.
  for (int count = 1; count <= 3; ++count) {
    const auto arrays = [count](Side& s, int first) {
      return std::vector<N_Vector>(s.v.begin() + first, s.v.begin() + first + count);
    };
    for (double a : kScalars) {
      for (double b : kScalars) {
        for (int out : {2, 1, 0}) {  // Z distinct, Z == Y, Z == X
          both("linear sum array", [&](Side& s) {
            std::vector<N_Vector> x = arrays(s, 0), y = arrays(s, count), z = arrays(s, 2 * count);
            N_Vector* into = out == 2 ? z.data() : out == 1 ? y.data() : x.data();
            return N_VLinearSumVectorArray(count, a, x.data(), b, y.data(), into);
          });
          reset();
        }
      }
    }
    std::vector<double> c = {0.75, -1.0, 2.5};
    both("scale array", [&](Side& s) {
      std::vector<N_Vector> x = arrays(s, 0), z = arrays(s, 2 * count);
      return N_VScaleVectorArray(count, c.data(), x.data(), z.data());
    });
    both("scale array in place", [&](Side& s) {
      std::vector<N_Vector> x = arrays(s, 0);
      return N_VScaleVectorArray(count, c.data(), x.data(), x.data());
    });
    both("const array", [&](Side& s) {
      std::vector<N_Vector> z = arrays(s, 2 * count);
      return N_VConstVectorArray(count, 0.25, z.data());
    });
    for (bool masked : {false, true}) {
      std::vector<double> n_library(3), n_compiled(3);
      for (auto [side, norms] : {std::pair{&library_, &n_library}, {&compiled_, &n_compiled}}) {
        std::vector<N_Vector> x = arrays(*side, 0), w = arrays(*side, count);
        if (masked) {
          N_VWrmsNormMaskVectorArray(count, x.data(), w.data(), side->v[6], norms->data());
        } else {
          N_VWrmsNormVectorArray(count, x.data(), w.data(), norms->data());
        }
      }
      EXPECT_EQ(n_library, n_compiled) << "wrms array, masked " << masked;
    }
  }
}

TEST_F(SerialVectorOps, MultiArrayOperationsMatchTheLibrary) {
  // nvec vectors in each of nsum arrays; every (nvec, nsum) branch.
  const std::vector<double> c = {1.0, -0.75, 2.5};
  for (int count = 1; count <= 2; ++count) {
    for (int sums = 1; sums <= 3; ++sums) {
      // Scale-add: Z[j][i] = a_j X[i] + Y[j][i], Y from v[count..], Z in place.
      both("scale add multi array", [&](Side& s) {
        std::vector<N_Vector> x(s.v.begin(), s.v.begin() + count);
        std::vector<std::vector<N_Vector>> y(static_cast<std::size_t>(sums));
        std::vector<N_Vector*> yp;
        for (int j = 0; j < sums; ++j) {
          auto& row = y[static_cast<std::size_t>(j)];
          for (int i = 0; i < count; ++i)
            row.push_back(s.v[static_cast<std::size_t>(count + j * count + i)]);
          yp.push_back(row.data());
        }
        return N_VScaleAddMultiVectorArray(count, sums, const_cast<double*>(c.data()), x.data(),
                                           yp.data(), yp.data());
      });
      reset();
      // Linear combination: Z[i] = sum_j c_j X[j][i], Z distinct and Z == X[0].
      for (bool in_place : {false, true}) {
        for (double c0 : {1.0, 0.5}) {
          std::vector<double> cc = c;
          cc[0] = c0;
          both("linear combination array", [&](Side& s) {
            std::vector<std::vector<N_Vector>> x(static_cast<std::size_t>(sums));
            std::vector<N_Vector*> xp;
            for (int j = 0; j < sums; ++j) {
              auto& row = x[static_cast<std::size_t>(j)];
              for (int i = 0; i < count; ++i)
                row.push_back(s.v[static_cast<std::size_t>(j * count + i)]);
              xp.push_back(row.data());
            }
            std::vector<N_Vector> z(s.v.end() - count, s.v.end());
            return N_VLinearCombinationVectorArray(count, sums, cc.data(), xp.data(),
                                                   in_place ? xp[0] : z.data());
          });
          reset();
        }
      }
    }
  }
}

TEST(SerialVectorOpsClone, ClonesCarryTheCompiledTable) {
  sundials::Context context;
  N_Vector v = N_VNew_Serial(10, context);
  use_compiled_serial_ops(v);
  N_Vector c = N_VClone(v);
  EXPECT_EQ(v->ops->nvlinearsum, c->ops->nvlinearsum);
  EXPECT_EQ(v->ops->nvlinearcombinationvectorarray, c->ops->nvlinearcombinationvectorarray);
  N_Vector library = N_VNew_Serial(10, context);
  EXPECT_NE(library->ops->nvlinearsum, c->ops->nvlinearsum);
  N_VDestroy(library);
  N_VDestroy(c);
  N_VDestroy(v);
}

}  // namespace
}  // namespace gaitlab::sundials_handles
