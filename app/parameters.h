#pragma once
/**
 * @file parameters.h
 * Reading .prm files (deal.II ParameterHandler) into the plain RunParameters
 * structs. Only this translation unit sees deal.II's ParameterHandler.
 */
#include <string>
#include <utility>
#include <vector>

#include "common/run_parameters.h"

namespace tsunamix
{
  /// Parse @p case_file (may be empty: all defaults), then apply the
  /// "-s Section/Sub/Name=value" overrides in order. Throws InputError with a
  /// message naming the file, the parameter and what is allowed.
  RunParameters read_parameters(const std::string &case_file,
                                const std::vector<std::string> &overrides);

  /// Every parameter of @p mode ("sph", "swe", "coupled" or "all") with its
  /// default and documentation, in .prm syntax.
  std::string parameter_documentation(const std::string &mode);
} // namespace tsunamix
