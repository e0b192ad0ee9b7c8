#include "laserslam/eval/relations_file.h"

#include <cmath>
#include <string_view>

#include "laserslam/common/error.h"
#include "laserslam/io/line_reader.h"
#include "laserslam/io/text_fields.h"

namespace laserslam {

RelationsFile read_relations(const std::filesystem::path& path) {
  LineReader reader(path.string());
  RelationsFile file;
  file.path = reader.path();
  while (const auto line = reader.next_line()) {
    const TextFields fields(*line, reader.path(), reader.line_number(), "relation");
    if (fields.size() == 0 || fields[0].front() == '#') continue;
    fields.require_exactly(8, "t1 t2 x y z roll pitch yaw");
    Relation relation;
    relation.line = reader.line_number();
    relation.timestamp1_s = fields.number(0, "t1");
    relation.timestamp2_s = fields.number(1, "t2");
    constexpr std::size_t kOutOfPlane[] = {4, 5, 6};
    constexpr std::string_view kOutOfPlaneNames[] = {"z", "roll", "pitch"};
    for (std::size_t i = 0; i < 3; ++i) {
      const double value = fields.number(kOutOfPlane[i], kOutOfPlaneNames[i]);
      if (std::abs(value) > 1e-6) {
        fields.fail(std::string(kOutOfPlaneNames[i]) + ": " + std::string(fields[kOutOfPlane[i]]) +
                    " is not 0; only planar relations can be evaluated");
      }
    }
    relation.motion = Pose2(fields.number(2, "x"), fields.number(3, "y"), fields.number(7, "yaw"));
    file.relations.push_back(relation);
  }
  if (file.relations.empty()) throw InputError(file.path, 0, "", "holds no relations");
  return file;
}

}  // namespace laserslam
