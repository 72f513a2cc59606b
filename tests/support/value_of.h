// The value of a Result that a test needs to go on, or the test case fails with
// the error's full text.
#ifndef AMLOC_TESTS_SUPPORT_VALUE_OF_H_
#define AMLOC_TESTS_SUPPORT_VALUE_OF_H_

#include <catch2/catch.hpp>
#include <utility>

#include "engine/common/status.h"

namespace amloc::test {

// Returns the value of `result`; fails the test case with its error otherwise.
template <typename T>
T ValueOf(Result<T> result) {
  if (!result.ok()) FAIL(result.error().ToString());
  return std::move(result).value();
}

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_VALUE_OF_H_
