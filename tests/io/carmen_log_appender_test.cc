// The recording writer: a valid CARMEN log at every moment, whole records only, and the same
// lines CarmenWriter writes.
#include "laserslam/io/carmen_log_appender.h"

#include <gtest/gtest.h>

#include "laserslam/io/carmen_reader.h"
#include "laserslam/io/carmen_writer.h"
#include "support/test_support.h"

namespace laserslam {
namespace {

LaserScan scan_at(double t) {
  LaserScan scan;
  scan.timestamp_s = t;
  scan.sensor = "lms1xx";
  scan.angle_min_rad = -2.0;
  scan.angle_increment_rad = 0.01;
  scan.range_max_m = 20.0;
  scan.ranges_m = {1.5f, 0.0f, 2.25f};
  return scan;
}

std::size_t scans_in(const std::filesystem::path& path) {
  CarmenReader reader(path.string());
  std::size_t count = 0;
  while (auto m = reader.next()) count += std::holds_alternative<LaserScan>(*m) ? 1 : 0;
  return count;
}

TEST(CarmenLogAppender, FileIsAValidLogWhileItGrows) {
  testing::TemporaryDirectory dir;
  const auto path = dir / "live.clf";
  CarmenLogAppender log(path, 0.0);  // flush every record
  EXPECT_EQ(scans_in(path), 0u);     // the header alone is a valid, empty log
  for (int i = 0; i < 5; ++i) {
    log.append(scan_at(10.0 + i));
    EXPECT_EQ(scans_in(path), static_cast<std::size_t>(i + 1));
    EXPECT_EQ(testing::read_text_file(path).back(), '\n');  // never a torn record
  }
  log.close();
  EXPECT_EQ(log.records(), 5u);
}

TEST(CarmenLogAppender, BuffersUntilTheIntervalAndWritesWhatCarmenWriterWrites) {
  testing::TemporaryDirectory dir;
  {
    CarmenLogAppender log(dir / "a.clf", 3600.0);
    log.append(scan_at(1.0));
    EXPECT_EQ(scans_in(dir / "a.clf"), 0u);  // still buffered
  }                                          // closed: flushed
  CarmenWriter writer(dir / "b.clf");
  writer.write(scan_at(1.0));
  writer.commit();
  EXPECT_EQ(testing::read_text_file(dir / "a.clf"), testing::read_text_file(dir / "b.clf"));
  EXPECT_EQ(carmen_line(scan_at(1.0)).rfind("ROBOTLASER1 ", 0), 0u);
}

}  // namespace
}  // namespace laserslam
