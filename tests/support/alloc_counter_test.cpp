// The allocation counter must itself be able to fail: it has to see new,
// malloc and an Eigen dynamic allocation, and see nothing for inline storage.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <vector>

#include "support/alloc_counter.hpp"

using ganglion::test::AllocationGuard;

TEST_CASE("allocation counter sees new, malloc and Eigen heap storage") {
  if (!ganglion::test::allocation_counting_available()) {
    MESSAGE("allocation counting is unavailable in sanitizer builds");
    return;
  }
  {
    AllocationGuard g;
    auto p = std::make_unique<int>(3);
    CHECK(g.count() == 1);
  }
  {
    AllocationGuard g;
    // Through a volatile pointer, so the compiler cannot elide the pair.
    void* volatile p = std::malloc(64);
    CHECK(g.count() == 1);
    std::free(p);
  }
  {
    AllocationGuard g;
    Eigen::VectorXd v(100);
    v.setZero();
    CHECK(g.count() >= 1);
  }
  {
    AllocationGuard g;
    std::vector<double> v;
    v.reserve(10);
    CHECK(g.count() == 1);
  }
}

TEST_CASE("allocation counter sees nothing for inline storage") {
  if (!ganglion::test::allocation_counting_available()) return;
  AllocationGuard g;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 32, 1> v(7);
  v.setOnes();
  double s = v.sum();
  CHECK(s == 7.0);
  CHECK(g.count() == 0);
}
