// Tests of daemon/truth_channel.h: SIL truth's own pipe from flotillad to the launcher's monitor.
#include "daemon/truth_channel.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

namespace flotilla::daemon {
namespace {

// Tests that records written to the pipe come out whole and in order, a partial record waiting for the rest.
TEST(TruthChannel, RecordsCrossThePipeWhole) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  std::unique_ptr<TruthChannel> channel;
  ASSERT_TRUE(TruthChannel::open(p[1], channel).ok());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(channel->write(TruthRecord{0.2 * i, 1.0 + i, -2.5, 0.125}));
  char buf[256];
  const ssize_t n = ::read(p[0], buf, sizeof(buf));
  ASSERT_EQ(n, 96);
  std::string bytes(buf, 80);  // two and a half records
  std::vector<TruthRecord> out;
  take_truth_records(bytes, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(bytes.size(), 16u);
  bytes.append(buf + 80, 16);
  take_truth_records(bytes, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(bytes.empty());
  EXPECT_DOUBLE_EQ(out[2].t_s, 0.4);
  EXPECT_DOUBLE_EQ(out[2].x_m, 3.0);
  EXPECT_DOUBLE_EQ(out[1].y_m, -2.5);
  ::close(p[0]);
}

// Tests that sil.truth_fd must be an open pipe, and that a closed reader is reported once, not per write.
TEST(TruthChannel, RefusesWhatIsNotAPipeAndReportsAGoneReaderOnce) {
  std::unique_ptr<TruthChannel> channel;
  Status closed = TruthChannel::open(1000, channel);
  ASSERT_FALSE(closed.ok());
  EXPECT_NE(closed.message().find("sil.truth_fd: 1000 is not open"), std::string::npos) << closed.message();
  FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  Status regular = TruthChannel::open(::dup(::fileno(file)), channel);
  std::fclose(file);
  ASSERT_FALSE(regular.ok());
  EXPECT_NE(regular.message().find("is not a pipe"), std::string::npos) << regular.message();
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  ASSERT_TRUE(TruthChannel::open(p[1], channel).ok());
  ::close(p[0]);  // the launcher is gone (SIGPIPE is ignored in flotillad and in this test)
  std::signal(SIGPIPE, SIG_IGN);
  EXPECT_FALSE(channel->write(TruthRecord{}));
  EXPECT_TRUE(channel->write(TruthRecord{}));
}

}  // namespace
}  // namespace flotilla::daemon
