#pragma once
// EXPECT that a call throws an exception of type E whose message contains every one of the given parts
// (typically the file's name and what was wrong with it).

#include <gtest/gtest.h>

#include <string>
#include <vector>

template <typename E, typename F>
void expectErrorNaming(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const E& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}
