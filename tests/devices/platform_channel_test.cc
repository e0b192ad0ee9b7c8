// The platform channel (platform_protocol.h): each message byte for byte as docs/devices.md
// defines it, bad lines rejected with a reason, and the server and the client over loopback TCP.
#include <gtest/gtest.h>

#include <thread>

#include "laserslam/common/error.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/platform_link.h"
#include "laserslam/devices/platform_server.h"

namespace laserslam {
namespace {

std::span<const std::uint8_t> bytes_of(const std::string& text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

TEST(PlatformProtocol, MessagesAreTheDocumentedLines) {
  EXPECT_EQ(encode_platform_message(PlatformHello{true, 0.1, ScanClock::kDevice}),
            "HELLO laserslam-platform 1 lockstep 0.1 device\n");
  EXPECT_EQ(encode_platform_message(PlatformHello{false, 0.02, ScanClock::kHost}),
            "HELLO laserslam-platform 1 realtime 0.02 host\n");
  EXPECT_EQ(encode_platform_message(VelocityCommand{0.5, -0.25}), "VEL 0.5 -0.25\n");
  EXPECT_EQ(encode_platform_message(Odometry{12.3, Pose2(1.5, -2.0, 0.75), 0.8, 0.125}),
            "ODOM 12.3 1.5 -2 0.75 0.8 0.125\n");
  EXPECT_EQ(encode_platform_message(PlatformTruth{12.3, Pose2(1.5, -2.0, 0.75), 2, 17.25}),
            "TRUTH 12.3 1.5 -2 0.75 2 17.25\n");
  EXPECT_EQ(encode_platform_message(PlatformError{"no\nnewline"}), "ERR no newline\n");
}

TEST(PlatformProtocol, LinesParseBackExactly) {
  // Shortest round-trip numbers: a pose goes through the channel without losing a bit.
  const Pose2 pose(30.123456789012345, -7.000000000000001, 3.0e-17);
  std::string line = encode_platform_message(Odometry{0.1, pose, 1.0 / 3.0, -2.0 / 7.0});
  line.pop_back();  // the LF
  const auto odometry = std::get<Odometry>(parse_platform_message(line));
  EXPECT_EQ(odometry.pose.x(), pose.x());
  EXPECT_EQ(odometry.pose.y(), pose.y());
  EXPECT_EQ(odometry.pose.theta(), pose.theta());
  EXPECT_EQ(odometry.translational_velocity_mps, 1.0 / 3.0);
  EXPECT_EQ(odometry.rotational_velocity_radps, -2.0 / 7.0);
  const auto hello = std::get<PlatformHello>(
      parse_platform_message("HELLO laserslam-platform 1 realtime 0.02 host\r"));
  EXPECT_FALSE(hello.lock_step);
  EXPECT_DOUBLE_EQ(hello.control_period_s, 0.02);
  EXPECT_EQ(hello.clock, ScanClock::kHost);
  const auto truth = std::get<PlatformTruth>(parse_platform_message("TRUTH 1 2 3 0.5 4 6.5"));
  EXPECT_EQ(truth.collisions, 4u);
  EXPECT_DOUBLE_EQ(truth.path_length_m, 6.5);
  EXPECT_EQ(std::get<PlatformError>(parse_platform_message("ERR what")).text, "what");
}

TEST(PlatformProtocol, BadLinesSayWhatIsWrong) {
  const auto error_of = [](const std::string& line) -> std::string {
    try {
      parse_platform_message(line);
    } catch (const ProtocolError& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of("GO 1 2").find("unknown message 'GO'"), std::string::npos);
  EXPECT_NE(error_of("VEL 1").find("'VEL' needs 2 fields, got 1"), std::string::npos);
  EXPECT_NE(error_of("VEL 1 x").find("not a finite number: 'x'"), std::string::npos);
  EXPECT_NE(error_of("VEL 1 nan").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of("VEL 1 2 ").find("needs 2 fields"), std::string::npos);
  EXPECT_NE(error_of("TRUTH 1 2 3 0 1.5 2").find("must be a count"), std::string::npos);
  EXPECT_NE(error_of("HELLO other 1 lockstep 0.1 device").find("greeting"), std::string::npos);
  EXPECT_NE(error_of("HELLO laserslam-platform 1 fast 0.1 device").find("unknown mode"),
            std::string::npos);
  EXPECT_NE(error_of("HELLO laserslam-platform 1 lockstep 0 device").find("period"),
            std::string::npos);
  // A control byte (here the next line's LF, as the fuzz target found) is named, never quoted:
  // the message stays one line.
  const std::string control = error_of("HELLO laserslam-platform 1 lockstep 0.1 device\nVEL");
  EXPECT_EQ(control, "platform: control byte 0x0a at column 47 of a line");
  EXPECT_NE(error_of("ERR \x1b[2J").find("control byte 0x1b at column 5"), std::string::npos);
}

TEST(PlatformProtocol, LineFinderWaitsForTheEndOfLineAndRejectsEndlessLines) {
  EXPECT_EQ(find_platform_line(bytes_of("VEL 1 2")).status, FrameMatch::Status::kIncomplete);
  const std::string two = "VEL 1 2\nVEL 3 4\n";
  const FrameMatch first = find_platform_line(bytes_of(two));
  EXPECT_EQ(first.status, FrameMatch::Status::kFrame);
  EXPECT_EQ(first.skipped, 0u);
  EXPECT_EQ(first.length, 8u);
  EXPECT_EQ(find_platform_line(bytes_of(std::string(600, 'x'))).status,
            FrameMatch::Status::kCorrupt);
}

TEST(PlatformChannel, CommandsReachTheServerAndOdometryTheClient) {
  PlatformServer server(0, PlatformHello{true, 0.1, ScanClock::kDevice});
  PlatformLink link("tcp://127.0.0.1:" + std::to_string(server.port()), 2.0);
  EXPECT_TRUE(link.hello().lock_step);
  EXPECT_DOUBLE_EQ(link.hello().control_period_s, 0.1);
  link.send({0.7, -0.1});
  link.send({0.8, 0.2});
  for (int i = 0; i < 200 && server.commands_waiting() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(server.commands_waiting(), 2u);
  EXPECT_DOUBLE_EQ(server.take_command()->speed_mps, 0.7);  // in the order sent
  EXPECT_DOUBLE_EQ(server.take_command()->turn_rate_radps, 0.2);
  EXPECT_FALSE(server.take_command());
  server.send({Odometry{0.1, Pose2(1, 2, 0.5), 0.7, -0.1},
               PlatformTruth{0.1, Pose2(1.1, 2, 0.5), 0, 0.07}});
  const auto odometry = link.next(2.0);
  ASSERT_TRUE(odometry);
  EXPECT_DOUBLE_EQ(std::get<Odometry>(*odometry).pose.y(), 2.0);
  const auto truth = link.next(2.0);
  ASSERT_TRUE(truth);
  EXPECT_DOUBLE_EQ(std::get<PlatformTruth>(*truth).pose.x(), 1.1);
  EXPECT_EQ(server.statistics().commands, 2u);
}

TEST(PlatformChannel, ALineTheServerCannotTakeIsAnsweredWithErr) {
  PlatformServer server(0, PlatformHello{false, 0.02, ScanClock::kHost});
  auto raw = connect_tcp("127.0.0.1", server.port(), 2.0);
  TelegramReader reader(*raw, find_platform_line);
  ASSERT_TRUE(reader.next(2.0));  // HELLO
  raw->write_all(bytes_of("VEL fast\n"), 1.0);
  const auto answer = reader.next(2.0);
  ASSERT_TRUE(answer);
  const std::string text(answer->begin(), answer->end());
  EXPECT_EQ(text.rfind("ERR platform: 'VEL' needs 2 fields", 0), 0u) << text;
  EXPECT_EQ(server.commands_waiting(), 0u);
  EXPECT_EQ(server.statistics().bad_lines, 1u);
}

TEST(PlatformChannel, WrongUrisAndARefusedLinkAreErrors) {
  EXPECT_THROW(PlatformLink("127.0.0.1:1", 0.5), ConfigError);
  EXPECT_THROW(PlatformLink("tcp://127.0.0.1:x", 0.5), ConfigError);
  EXPECT_THROW(PlatformLink("tcp://127.0.0.1:1", 0.5), DeviceError);
}

}  // namespace
}  // namespace laserslam
