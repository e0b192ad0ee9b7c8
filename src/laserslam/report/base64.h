#pragma once

#include <string>
#include <string_view>

namespace laserslam {

// Standard base64 (RFC 4648 §4, with padding), for binary data embedded in a page.
std::string base64_encode(std::string_view bytes);

}  // namespace laserslam
