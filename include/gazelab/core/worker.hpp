#pragma once
// A worker thread that runs jobs in the order they were posted, off the caller's thread, with a short bounded queue
// (the caller waits while it is full, so a slow disk slows the run instead of filling memory). A job's failure is
// kept, the jobs after it are skipped, and it is thrown on the caller's thread: by every later post, or by finish
// when no post has thrown it yet (the caller hears of it once before finish).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace gazelab {

class OrderedWorker {
 public:
  explicit OrderedWorker(size_t capacity = 8);  // (at least 1)
  ~OrderedWorker();  // runs what is queued, then joins; a failure then is dropped (call finish to hear of it)
  OrderedWorker(const OrderedWorker&) = delete;
  OrderedWorker& operator=(const OrderedWorker&) = delete;

  // Queues a job; throws std::runtime_error with an earlier job's message if one failed (the rest are skipped).
  void post(std::function<void()> job);
  // Waits until every queued job has run; throws std::runtime_error with the first failure's message unless a post
  // already threw it.
  void finish();

 private:
  void loop();

  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  bool busy_ = false;
  bool closing_ = false;
  bool failed_ = false;    // a job failed: error_ says how
  bool reported_ = false;  // and the caller has been told
  std::string error_;
  std::thread thread_;  // last: it starts once the rest exist
};

}  // namespace gazelab
