#pragma once
// A log's extra columns, each source naming its columns where it gives their values, so no two lists are matched by
// order: a source is its names and one function that appends exactly that many values for the current frame.

#include <functional>
#include <string>
#include <vector>

namespace gazelab {

class Columns {
 public:
  using Fill = std::function<void(std::vector<double>&)>;
  // Names, and the function that appends their values (one per name, in order; NaN where there is none).
  void add(std::vector<std::string> names, Fill fill);
  // One column and its value.
  void add(const std::string& name, std::function<double()> value);
  const std::vector<std::string>& names() const { return names_; }
  // out becomes this frame's values; throws std::logic_error naming the source that gave too few or too many.
  void fill(std::vector<double>& out) const;

 private:
  struct Source {
    size_t first, count;  // its names in names_
    Fill fill;
  };
  std::vector<std::string> names_;
  std::vector<Source> sources_;
};

}  // namespace gazelab
