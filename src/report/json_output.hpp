// Private helper of the report layer: Eigen values as JSON (NaN and infinity become null).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>

namespace tremor::report_detail {

inline nlohmann::ordered_json number_json(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

inline nlohmann::ordered_json to_json(const Eigen::VectorXd& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number_json(v(i)));
  return a;
}

inline nlohmann::ordered_json to_json(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::ordered_json r = nlohmann::ordered_json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) r.push_back(number_json(m(i, j)));
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace tremor::report_detail
