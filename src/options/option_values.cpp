#include "options/option_values.hpp"

#include "io/numeric_csv.hpp"

namespace gaitlab {

po::typed_value<double>* number_with_default(double value) {
  return po::value<double>()->default_value(value, format_double(value));
}

}  // namespace gaitlab
