#include "python/keyword_options.hpp"

#include <algorithm>

namespace gaitlab::python {
namespace {

std::string value_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string joined;
    for (const py::handle& item : value) joined += (joined.empty() ? "" : ",") + value_text(item);
    return joined;
  }
  // int, float, numpy scalars: repr is the shortest text that reads back
  // to the same number.
  return py::repr(value).cast<std::string>();
}

}  // namespace

std::vector<std::string> keyword_tokens(const po::options_description& options,
                                        const py::dict& keywords) {
  std::vector<std::string> tokens;
  for (const auto& [key, value] : keywords) {
    if (value.is_none()) continue;
    std::string name = key.cast<std::string>();
    std::replace(name.begin(), name.end(), '_', '-');
    const po::option_description* option = options.find_nothrow(name, false);
    if (option && option->semantic()->max_tokens() == 0) {
      // A switch: present or absent.
      if (value_text(value) == "true") tokens.push_back("--" + name);
      continue;
    }
    tokens.push_back("--" + name + "=" + value_text(value));
  }
  return tokens;
}

po::variables_map parse_tokens(const po::options_description& options,
                               const std::vector<std::string>& tokens) {
  po::variables_map vm;
  po::store(po::command_line_parser(tokens).options(options).run(), vm);
  po::notify(vm);
  return vm;
}

}  // namespace gaitlab::python
