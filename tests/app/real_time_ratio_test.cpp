// The run summary's speed in words: faster or slower, never "0× faster" for a slow run.
#include <gtest/gtest.h>

#include "real_time_ratio.hpp"

namespace rfem::app {
namespace {

TEST(RealTimeRatio, SaysFasterOrSlower) {
    EXPECT_EQ(realTimeRatio(30.0, 0.0071), "4225× faster than real time");
    EXPECT_EQ(realTimeRatio(1.0, 7.1524), "7.2× slower than real time");  // was "0× faster"
    EXPECT_EQ(realTimeRatio(1.0, 0.25), "4× faster than real time");
    EXPECT_EQ(realTimeRatio(1.0, 1.02), "as fast as real time");
    EXPECT_EQ(realTimeRatio(1.0, 150.0), "150× slower than real time");
    EXPECT_EQ(realTimeRatio(0.0, 1.0), "") << "a run that simulated nothing";
    EXPECT_EQ(realTimeRatio(1.0, 0.0), "");
}

}  // namespace
}  // namespace rfem::app
