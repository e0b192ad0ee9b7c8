// Reading a log while another program writes it: whole lines only, appended lines read on,
// a file that appears later waited for.
#include "laserslam/io/growing_log.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "laserslam/common/error.h"
#include "laserslam/io/carmen_writer.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

ImuSample imu_at(double t) {
  ImuSample sample;
  sample.timestamp_s = t;
  sample.linear_acceleration_mps2 = {0.1, -0.2, 9.81};
  sample.orientation = Eigen::Quaterniond(1.0, 0.0, 0.0, 0.0);
  return sample;
}

// Appends raw bytes, as a logger's write(2) calls would.
class Writer {
 public:
  explicit Writer(const std::filesystem::path& path)
      : fd_(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644)) {}
  ~Writer() { ::close(fd_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  void write(const std::string& text) {
    ASSERT_EQ(::write(fd_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }

 private:
  int fd_;
};

double time_of(const std::optional<Measurement>& m) { return m ? timestamp_of(*m) : -1.0; }

TEST(GrowingLog, ReadsLinesAsTheyAreCompletedAndWaitsAtTheEnd) {
  testing::TemporaryDirectory dir;
  const auto path = dir / "imu.log";
  GrowingLog log(path.string());
  EXPECT_FALSE(log.next(0.02));  // not there yet: waited for, no error
  EXPECT_FALSE(log.opened());
  Writer writer(path);
  const std::string first = carmen_line(imu_at(1.0));
  const std::string second = carmen_line(imu_at(1.01));
  writer.write("# an IMU logger's header\n" + first + second.substr(0, 20));
  EXPECT_DOUBLE_EQ(time_of(log.next(0.5)), 1.0);
  EXPECT_FALSE(log.next(0.02));  // the second line is not complete: held back
  writer.write(second.substr(20));
  EXPECT_DOUBLE_EQ(time_of(log.next(0.5)), 1.01);
  EXPECT_EQ(log.line_number(), 3u);
  EXPECT_FALSE(log.next(0.02));
  writer.write(carmen_line(imu_at(1.02)) + carmen_line(imu_at(1.03)));
  EXPECT_DOUBLE_EQ(time_of(log.next(0.5)), 1.02);
  EXPECT_DOUBLE_EQ(time_of(log.next(0.5)), 1.03);
  const auto sample = std::get<ImuSample>(*CarmenReader(path.string()).next());
  EXPECT_DOUBLE_EQ(sample.linear_acceleration_mps2.z(), 9.81);
}

TEST(GrowingLog, MalformedLineNamesFileAndLine) {
  testing::TemporaryDirectory dir;
  const auto path = dir / "imu.log";
  Writer writer(path);
  writer.write(carmen_line(imu_at(1.0)) + "IMU 1 2 x\n");
  GrowingLog log(path.string());
  EXPECT_TRUE(log.next(0.5));
  try {
    log.next(0.5);
    FAIL() << "no error for a malformed IMU line";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string() + ":2"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace laserslam
