// What the algorithm suites share to drive an algorithm through its factory entry and a knowledge base:
// make one, refuse bad arguments, and put a vehicle's location where the algorithm reads it.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "algorithms/algorithm_factory.h"
#include "kb/knowledge_base.h"
#include "kb/record.h"

namespace flotilla::algorithms::testing {

/// Writes agent.ID.location = [x, y, 0] as the vehicle's daemon would; fails the test if the KB refuses.
inline void put_location(kb::KnowledgeBase& kb, const std::string& id, const Eigen::Vector2d& p) {
  ASSERT_TRUE(kb.set("agent." + id + ".location", kb::Value(std::vector<double>{p.x(), p.y(), 0.0})).ok());
}

/// The algorithm `name` made from `args`; fails the test (and returns null) if the factory refuses them.
inline std::unique_ptr<Algorithm> make(std::string_view name, const AlgorithmArgs& args) {
  std::unique_ptr<Algorithm> a;
  Status s = make_algorithm(name, args, a);
  EXPECT_TRUE(s.ok()) << s.message();
  return a;
}

/// A factory call that must be refused.
struct BadArgsCase {
  const char* algorithm;
  AlgorithmArgs args;
  const char* named;  // the message must contain this
};

/// Expects make_algorithm to refuse `c` with a message naming `c.named`, and to leave no algorithm.
inline void expect_refused_naming_the_argument(const BadArgsCase& c) {
  std::unique_ptr<Algorithm> out;
  Status s = make_algorithm(c.algorithm, c.args, out);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(c.named), std::string::npos) << s.message();
  EXPECT_EQ(out, nullptr);
}

}  // namespace flotilla::algorithms::testing
