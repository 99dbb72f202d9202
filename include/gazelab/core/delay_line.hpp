#pragma once
// A delay line: values go in with the time they are due and come out, in order, once that time has come. The loop
// uses it for processing latency; a plant's dead time is the same part.

#include <deque>
#include <iterator>
#include <utility>
#include <vector>

namespace gazelab {

template <class T>
class DelayLine {
 public:
  // Kept in order of due time (values due at the same time, to within 1e-9 s, in the order pushed: the one
  // decided last is the one left standing): a value due sooner is not held behind one due later.
  void push(double due, T value) {
    auto it = queue_.end();
    while (it != queue_.begin() && std::prev(it)->first > due + 1e-9) --it;
    queue_.emplace(it, due, std::move(value));
  }
  // Every value due by `now`, oldest first.
  std::vector<T> pop_due(double now) {
    std::vector<T> out;
    while (!queue_.empty() && queue_.front().first <= now + 1e-9) {
      out.push_back(std::move(queue_.front().second));
      queue_.pop_front();
    }
    return out;
  }
  bool has_due(double now) const { return !queue_.empty() && queue_.front().first <= now + 1e-9; }
  bool empty() const { return queue_.empty(); }

 private:
  std::deque<std::pair<double, T>> queue_;
};

}  // namespace gazelab
