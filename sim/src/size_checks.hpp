#pragma once
// Size checks at the API boundary of sim/ (programming errors, not bad input).

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace palpate::sim {

inline void require_size(Eigen::Index actual, Eigen::Index expected, const char* what) {
  if (actual != expected)
    throw std::invalid_argument(std::string(what) + " has size " + std::to_string(actual) + ", expected " +
                                std::to_string(expected));
}

}  // namespace palpate::sim
