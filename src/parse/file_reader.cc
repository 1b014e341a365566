// ReadTextFile: whole-file reads with a diagnostic instead of an exception.
#include "parse/file_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace kse {

std::optional<std::string> ReadTextFile(const std::string& path, const std::string& display_name,
                                        DiagnosticSink& sink) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.Error(SourceRange{display_name, {}, {}}, std::string("cannot open file: ") + std::strerror(errno));
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    sink.Error(SourceRange{display_name, {}, {}}, "cannot read file");
    return std::nullopt;
  }
  return text.str();
}

}  // namespace kse
