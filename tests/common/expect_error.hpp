#pragma once
// Asserts that a call throws wbtune::Error whose message contains every given fragment, so
// the bad-input tests check that the message names the offending waypoint/coordinate/value.
#include "wbtune/common/error.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

template <typename Call>
void expect_error_mentioning(Call&& call, std::initializer_list<std::string> fragments) {
  try {
    call();
  } catch (const wbtune::Error& error) {
    const std::string message = error.what();
    for (const auto& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << "message \"" << message << "\" lacks \"" << fragment << "\"";
    }
    return;
  }
  ADD_FAILURE() << "expected wbtune::Error";
}

// The message of the wbtune::Error that `call` throws ("" when it throws none), for matchers.
template <typename Call>
std::string error_of(Call&& call) {
  try {
    call();
  } catch (const wbtune::Error& error) {
    return error.what();
  }
  return "";
}
