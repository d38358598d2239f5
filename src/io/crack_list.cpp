#include "io/crack_list.hpp"

#include "core/units.hpp"
#include "io/csv_writer.hpp"
#include "io/run_directory.hpp"

namespace hlpm {

const std::vector<std::string>& cracks_columns() {
  static const std::vector<std::string> c = {
      "crack_id",   "role",     "start_time_ms",     "start_x_cm",   "start_y_cm",
      "tip_x_cm",   "tip_y_cm", "x_min_cm",          "x_max_cm",     "y_min_cm",
      "y_max_cm",   "length_cm", "mouth_distance_cm", "broken_bonds", "interface_broken_bonds",
      "materials"};
  return c;
}

void write_cracks_csv(const std::filesystem::path& path, const std::vector<CrackRecord>& cracks,
                      const std::vector<std::string>& material_names) {
  std::string text;
  for (std::size_t i = 0; i < cracks_columns().size(); ++i) {
    if (i) text += ',';
    text += cracks_columns()[i];
  }
  text += '\n';
  for (std::size_t id = 0; id < cracks.size(); ++id) {
    const CrackRecord& c = cracks[id];
    std::string materials;
    for (int m : c.materials) {
      if (!materials.empty()) materials += '+';
      materials += m >= 0 && static_cast<std::size_t>(m) < material_names.size() ? material_names[static_cast<std::size_t>(m)]
                                                                                 : std::to_string(m);
    }
    text += std::to_string(id);
    text += c.main ? ",main" : ",secondary";
    for (double v : {c.start_time / units::s_per_ms, c.start_x, c.start_y, c.tip_x, c.tip_y, c.x_min, c.x_max, c.y_min,
                     c.y_max, c.length, c.mouth_distance}) {
      text += ',';
      text += format_number(v);
    }
    for (std::size_t n : {c.broken_bonds, c.interface_bonds}) {
      text += ',';
      text += std::to_string(n);
    }
    text += ',';
    text += materials;
    text += '\n';
  }
  write_file_atomically(path, text);
}

}  // namespace hlpm
