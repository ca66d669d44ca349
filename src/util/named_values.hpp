// Enumerations and the names files and options give them, one table per
// enumeration: parse_named turns a name into its value (an unknown name
// throws std::invalid_argument listing the choices), name_of a value into
// its name. The one way the lab names its choices.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace gaitlab {

template <typename E>
struct Named {
  E value;
  const char* name;
};

// "unknown WHAT 'name' (choices: a, b, c)" for a name not in the table.
template <typename E, std::size_t N>
E parse_named(const Named<E> (&table)[N], const std::string& name, const char* what) {
  std::string known;
  for (const Named<E>& n : table) {
    if (name == n.name) return n.value;
    known += (known.empty() ? "" : ", ") + std::string(n.name);
  }
  throw std::invalid_argument("unknown " + std::string(what) + " '" + name +
                              "' (choices: " + known + ")");
}

template <typename E, std::size_t N>
std::string name_of(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table) {
    if (n.value == value) return n.name;
  }
  return "?";
}

}  // namespace gaitlab
