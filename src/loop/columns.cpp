#include "gazelab/loop/columns.hpp"

#include <stdexcept>
#include <utility>

namespace gazelab {

void Columns::add(std::vector<std::string> names, Fill fill) {
  if (names.empty()) return;
  sources_.push_back({names_.size(), names.size(), std::move(fill)});
  for (auto& n : names) names_.push_back(std::move(n));
}

void Columns::add(const std::string& name, std::function<double()> value) {
  add(std::vector<std::string>{name}, [value = std::move(value)](std::vector<double>& out) { out.push_back(value()); });
}

void Columns::fill(std::vector<double>& out) const {
  out.clear();
  out.reserve(names_.size());
  for (const auto& s : sources_) {
    const size_t before = out.size();
    s.fill(out);
    if (out.size() - before != s.count)
      throw std::logic_error("log columns from " + names_[s.first] + ": " + std::to_string(out.size() - before) +
                             " values for " + std::to_string(s.count) + " names");
  }
}

}  // namespace gazelab
