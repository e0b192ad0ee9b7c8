// CoLa framing and fields against the telegrams printed in SICK's documents (TiM781 operating
// instructions 8024231 §7.3.2, LMS5xx operating instructions 8013796 §3.7, "Telegram
// structure" tables), byte for byte.
#include "laserslam/devices/cola_telegram.h"

#include <gtest/gtest.h>

#include "laserslam/devices/cola_commands.h"
#include "laserslam/devices/device_error.h"

namespace laserslam {
namespace {

std::vector<std::uint8_t> bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (const int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

std::vector<std::uint8_t> text(const std::string& s) { return {s.begin(), s.end()}; }

TEST(ColaTelegram, PollRequestMatchesTheDocumentInBothFormats) {
  // "sRN LMDscandata": binary 02 02 02 02 00 00 00 0F 73 52 4E ... 61 05, ASCII 02 73 52 ... 03.
  EXPECT_EQ(encode_cola_frame(ColaFormat::kBinary,
                              cola_request(ColaFormat::kBinary, "sRN", "LMDscandata")),
            bytes({0x02, 0x02, 0x02, 0x02, 0x00, 0x00, 0x00, 0x0F, 0x73, 0x52, 0x4E, 0x20,
                   0x4C, 0x4D, 0x44, 0x73, 0x63, 0x61, 0x6E, 0x64, 0x61, 0x74, 0x61, 0x05}));
  EXPECT_EQ(
      encode_cola_frame(ColaFormat::kAscii, cola_request(ColaFormat::kAscii, "sRN", "LMDscandata")),
      bytes({0x02, 0x73, 0x52, 0x4E, 0x20, 0x4C, 0x4D, 0x44, 0x73, 0x63, 0x61, 0x6E, 0x64, 0x61,
             0x74, 0x61, 0x03}));
}

TEST(ColaTelegram, ScanOutputAndLoginRequestsMatchTheDocuments) {
  // "<STX>sEN{SPC}LMDscandata{SPC}1<ETX>" = 02 73 45 4E 20 4C 4D 44 73 63 61 6E 64 61 74 61 20
  // 31 03.
  EXPECT_EQ(
      encode_cola_frame(ColaFormat::kAscii, cola_scandata_events_request(ColaFormat::kAscii, true)),
      bytes({0x02, 0x73, 0x45, 0x4E, 0x20, 0x4C, 0x4D, 0x44, 0x73, 0x63, 0x61, 0x6E, 0x64, 0x61,
             0x74, 0x61, 0x20, 0x31, 0x03}));
  // "<STX>sMN SetAccessMode 03 F4724744<ETX>".
  EXPECT_EQ(cola_login_request(ColaFormat::kAscii, 3, 0xF4724744),
            text("sMN SetAccessMode 03 F4724744"));
  // Binary, as a real LMS111 host sent it (the capture's first telegram).
  EXPECT_EQ(encode_cola_frame(ColaFormat::kBinary,
                              cola_login_request(ColaFormat::kBinary, 3, 0xF4724744)),
            bytes({0x02, 0x02, 0x02, 0x02, 0x00, 0x00, 0x00, 0x17, 0x73, 0x4d, 0x4e,
                   0x20, 0x53, 0x65, 0x74, 0x41, 0x63, 0x63, 0x65, 0x73, 0x73, 0x4d,
                   0x6f, 0x64, 0x65, 0x20, 0x03, 0xf4, 0x72, 0x47, 0x44, 0xb3}));
}

TEST(ColaTelegram, BinaryFinderSkipsGarbageAndRejectsBadChecksums) {
  const auto frame =
      encode_cola_frame(ColaFormat::kBinary, cola_request(ColaFormat::kBinary, "sRN", "Run"));
  std::vector<std::uint8_t> stream = text("xx\x01");
  stream.insert(stream.end(), frame.begin(), frame.end());
  FrameMatch match = find_cola_b_frame(stream);
  EXPECT_EQ(match.status, FrameMatch::Status::kFrame);
  EXPECT_EQ(match.skipped, 3u);
  EXPECT_EQ(match.length, frame.size());

  std::vector<std::uint8_t> broken = frame;
  broken.back() ^= 1;
  match = find_cola_b_frame(broken);
  EXPECT_EQ(match.status, FrameMatch::Status::kCorrupt);
  EXPECT_EQ(match.length, 4u);  // only the magic is dropped

  const std::vector<std::uint8_t> half(frame.begin(), frame.begin() + 10);
  EXPECT_EQ(find_cola_b_frame(half).status, FrameMatch::Status::kIncomplete);
}

TEST(ColaTelegram, AsciiFinderDropsAnInterruptedFrame) {
  std::vector<std::uint8_t> stream = text("\x02sRN Fir");  // torn, then a whole frame
  const auto whole = text("\x02sRA Run 1\x03");
  stream.insert(stream.end(), whole.begin(), whole.end());
  const FrameMatch match = find_cola_a_frame(stream);
  ASSERT_EQ(match.status, FrameMatch::Status::kFrame);
  EXPECT_EQ(match.skipped, 8u);
  EXPECT_EQ(match.length, whole.size());
}

TEST(ColaTelegram, FieldsRoundTripInBothFormats) {
  for (const ColaFormat format : {ColaFormat::kBinary, ColaFormat::kAscii}) {
    const auto payload = ColaWriter(format, "sRA", "Test")
                             .u8(7)
                             .u16(513)
                             .u32(0xDEADBEEF)
                             .i32(-450000)
                             .f32(0.1f)
                             .fixed_string("DIST1")
                             .flex_string("V1.80")
                             .payload();
    ColaReader reader(payload, format);
    EXPECT_EQ(reader.word(), "sRA");
    EXPECT_EQ(reader.word(), "Test");
    EXPECT_EQ(reader.u8(), 7);
    EXPECT_EQ(reader.u16(), 513);
    EXPECT_EQ(reader.u32(), 0xDEADBEEFu);
    EXPECT_EQ(reader.i32(), -450000);
    EXPECT_EQ(reader.f32(), 0.1f);
    EXPECT_EQ(reader.fixed_string(5), "DIST1");
    EXPECT_EQ(reader.flex_string(), "V1.80");
    EXPECT_TRUE(reader.at_end());
    EXPECT_THROW(reader.u8(), ProtocolError);
  }
  // CoLa-A writes hexadecimal without leading zeros and reals as their IEEE bits.
  EXPECT_EQ(ColaWriter(ColaFormat::kAscii, "sSN", "X").u16(0x1388).i32(-450000).f32(1.0f).payload(),
            text("sSN X 1388 FFF92230 3F800000"));
  // Decimal with a sign is accepted too ("+20").
  const auto decimal = text("sWN X +20 -1");
  ColaReader reader(decimal, ColaFormat::kAscii);
  reader.word();
  reader.word();
  EXPECT_EQ(reader.u16(), 20);
  EXPECT_EQ(reader.i32(), -1);
}

TEST(ColaTelegram, ErrorAnswersNameTheirCode) {
  for (const ColaFormat format : {ColaFormat::kBinary, ColaFormat::kAscii}) {
    const ColaHeader header = parse_cola_header(cola_error_answer(format, 2), format);
    EXPECT_EQ(header.type, "sFA");
    EXPECT_EQ(header.name, "2");
  }
  EXPECT_EQ(cola_error_text(2), "unknown method");
}

}  // namespace
}  // namespace laserslam
