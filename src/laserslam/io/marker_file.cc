#include "laserslam/io/marker_file.h"

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/line_reader.h"
#include "laserslam/io/number_format.h"
#include "laserslam/io/text_fields.h"

namespace laserslam {

void write_markers(const std::filesystem::path& path, const std::vector<ReferenceMarker>& markers) {
  AtomicFile file(path);
  file.stream() << "# id x_m y_m timestamp_s\n";
  for (const auto& marker : markers) {
    file.stream() << marker.id << " " << format_number(marker.position_m.x()) << " "
                  << format_number(marker.position_m.y()) << " "
                  << format_number(marker.timestamp_s) << "\n";
  }
  file.commit();
}

std::vector<ReferenceMarker> read_markers(const std::filesystem::path& path) {
  LineReader reader(path.string());
  std::vector<ReferenceMarker> markers;
  while (const auto line = reader.next_line()) {
    const TextFields fields(*line, reader.path(), reader.line_number());
    if (fields.size() == 0 || fields[0].front() == '#') continue;
    fields.require_exactly(4, "id x_m y_m timestamp_s");
    ReferenceMarker marker;
    marker.id = std::string(fields[0]);
    marker.position_m = {fields.number(1, "x_m"), fields.number(2, "y_m")};
    marker.timestamp_s = fields.number(3, "timestamp_s");
    markers.push_back(marker);
  }
  return markers;
}

}  // namespace laserslam
