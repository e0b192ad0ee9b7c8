#include "capture_replay.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "laserslam/devices/cola_commands.h"
#include "laserslam/devices/cola_telegram.h"
#include "laserslam/devices/device_error.h"
#include "laserslam/devices/telegram_reader.h"

namespace laserslam::testing {
namespace {

std::string read_gzip(const std::filesystem::path& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw std::runtime_error("cannot open " + path.string());
  std::string text;
  std::array<char, 1 << 16> chunk{};
  int count = 0;
  while ((count = gzread(file, chunk.data(), static_cast<unsigned>(chunk.size()))) > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(count));
  }
  gzclose(file);
  return text;
}

std::vector<std::uint8_t> parse_hex_bytes(const std::string& text) {
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i + 1 < text.size(); i += 3) {
    bytes.push_back(static_cast<std::uint8_t>(std::stoi(text.substr(i, 2), nullptr, 16)));
  }
  return bytes;
}

std::string hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text;
  for (const std::uint8_t b : bytes) {
    text += kDigits[b >> 4];
    text += kDigits[b & 15];
  }
  return text;
}

// "<type> <name> <hex of the data after the name>".
std::string describe(std::span<const std::uint8_t> frame) {
  const auto payload = cola_frame_payload(ColaFormat::kBinary, frame);
  const ColaHeader header = parse_cola_header(payload, ColaFormat::kBinary);
  const std::size_t data_start =
      std::min(payload.size(), header.type.size() + header.name.size() + 2);
  return header.type + " " + header.name + " " + hex(payload.subspan(data_start));
}

}  // namespace

std::vector<CapturedTelegram> load_cola_capture(const std::filesystem::path& path) {
  const nlohmann::json entries = nlohmann::json::parse(read_gzip(path));
  std::vector<CapturedTelegram> capture;
  for (const auto& entry : entries) {
    const auto& tcp = entry.at("_source").at("layers").at("tcp");
    CapturedTelegram telegram;
    telegram.time_s = std::stod(tcp.at("Timestamps").at("tcp.time_relative").get<std::string>());
    telegram.bytes = parse_hex_bytes(tcp.at("tcp.payload").get<std::string>());
    const ColaHeader header = parse_cola_header(
        cola_frame_payload(ColaFormat::kBinary, telegram.bytes), ColaFormat::kBinary);
    telegram.type = header.type;
    telegram.name = header.name;
    telegram.from_device = telegram.type == "sRA" || telegram.type == "sWA" ||
                           telegram.type == "sAN" || telegram.type == "sEA" ||
                           telegram.type == "sSN" || telegram.type == "sFA";
    capture.push_back(std::move(telegram));
  }
  return capture;
}

CaptureReplayServer::CaptureReplayServer(std::vector<CapturedTelegram> capture, double time_scale)
    : capture_(std::move(capture)), time_scale_(time_scale), listener_(0) {
  thread_ = std::thread([this] { run(); });
}

CaptureReplayServer::~CaptureReplayServer() { stop(); }

void CaptureReplayServer::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::vector<std::string> CaptureReplayServer::requests() {
  stop();
  return requests_;
}

void CaptureReplayServer::answer(const CapturedTelegram& request,
                                 std::vector<std::pair<double, std::size_t>>& due, double now) {
  // The first request of the same type, name and data in the capture, and the device's answer
  // to it (the first telegram from the device after it with the answer type and the same name).
  const std::string wanted = describe(request.bytes);
  for (std::size_t i = 0; i < capture_.size(); ++i) {
    if (capture_[i].from_device || describe(capture_[i].bytes) != wanted) continue;
    const std::string answer_type = cola_answer_type(capture_[i].type);
    for (std::size_t j = i + 1; j < capture_.size(); ++j) {
      if (capture_[j].type != answer_type || capture_[j].name != capture_[i].name) continue;
      const double answered_at = now + (capture_[j].time_s - capture_[i].time_s) * time_scale_;
      due.emplace_back(answered_at, j);
      if (capture_[i].type == "sEN" && capture_[i].name == "LMDscandata") {
        for (std::size_t k = j + 1; k < capture_.size(); ++k) {
          if (capture_[k].type == "sSN" && capture_[k].name == "LMDscandata") {
            due.emplace_back(answered_at + (capture_[k].time_s - capture_[j].time_s) * time_scale_,
                             k);
          }
        }
      }
      return;
    }
    return;
  }
}

void CaptureReplayServer::run() {
  std::unique_ptr<FdStream> client;
  while (!stop_ && !client) client = listener_.accept(0.05);
  if (!client) return;
  TelegramReader reader(*client, find_cola_b_frame);
  std::vector<std::pair<double, std::size_t>> due;  // (steady time, capture index)
  try {
    while (!stop_) {
      std::sort(due.begin(), due.end());
      const double now = steady_seconds();
      while (!due.empty() && due.front().first <= now) {
        client->write_all(capture_[due.front().second].bytes, 1.0);
        due.erase(due.begin());
      }
      const double wait = due.empty() ? 0.01 : std::clamp(due.front().first - now, 0.0, 0.01);
      if (auto frame = reader.next(wait)) {
        CapturedTelegram request;
        request.bytes = *frame;
        requests_.push_back(describe(request.bytes));
        answer(request, due, steady_seconds());
      }
    }
  } catch (const DeviceError&) {
    // The driver closed the connection.
  }
}

}  // namespace laserslam::testing
