#include "io/hole_list.hpp"

#include "io/csv_writer.hpp"
#include "io/run_directory.hpp"

namespace hlpm {

const std::vector<std::string>& holes_columns() {
  static const std::vector<std::string> c = {"field", "kind", "x_cm", "y_cm", "radius_cm"};
  return c;
}

void write_holes_csv(const std::filesystem::path& path, const std::vector<PlacedField>& fields) {
  std::string text;
  for (std::size_t i = 0; i < holes_columns().size(); ++i) {
    if (i) text += ',';
    text += holes_columns()[i];
  }
  text += '\n';
  for (std::size_t f = 0; f < fields.size(); ++f)
    for (const Circle& c : fields[f].circles) {
      text += std::to_string(f);
      text += ',';
      text += fields[f].material.empty() ? std::string("hole") : fields[f].material;
      for (double v : {c.x, c.y, c.radius}) {
        text += ',';
        text += format_number(v);
      }
      text += '\n';
    }
  write_file_atomically(path, text);
}

}  // namespace hlpm
