// The loop's delay line: values come out once due, in order of due time, so a value due soon (a gyro's command,
// sent at once) is never held behind one due later (a frame's command, one processing latency away).

#include <gtest/gtest.h>

#include <string>

#include "gazelab/core/delay_line.hpp"

namespace gazelab {
namespace {

TEST(DelayLine, ValuesComeOutOnceDueInOrderOfDueTime) {
  DelayLine<std::string> line;
  line.push(0.020, "frame");
  line.push(0.005, "gyro 1");
  line.push(0.010, "gyro 2");
  line.push(0.010, "gyro 2b");  // due together: in the order pushed
  EXPECT_TRUE(line.pop_due(0.004).empty());
  EXPECT_EQ(line.pop_due(0.006), std::vector<std::string>{"gyro 1"});
  EXPECT_EQ(line.pop_due(0.015), (std::vector<std::string>{"gyro 2", "gyro 2b"}));
  EXPECT_FALSE(line.has_due(0.019));
  EXPECT_EQ(line.pop_due(0.020), std::vector<std::string>{"frame"});
  EXPECT_TRUE(line.empty());
}

TEST(DelayLine, ValuesDueTogetherToRoundingComeOutInTheOrderPushed) {
  // A frame's command sent at 0.1 s with 0.02 s of latency, and a gyro's sent at once at its 0.12 s tick: due
  // at the same instant but for the last bits of their sums, the one decided later (the gyro's) comes out last
  // and is the one the joints keep.
  DelayLine<std::string> line;
  const double frame_due = 0.1 + 0.02, gyro_due = 24 * 0.005;
  ASSERT_NE(frame_due, gyro_due);  // 0.12000000000000001 against 0.12
  line.push(frame_due, "frame");
  line.push(gyro_due, "gyro");
  EXPECT_EQ(line.pop_due(0.12), (std::vector<std::string>{"frame", "gyro"}));
}

}  // namespace
}  // namespace gazelab
