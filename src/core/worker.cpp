#include "gazelab/core/worker.hpp"

#include <stdexcept>

namespace gazelab {

OrderedWorker::OrderedWorker(size_t capacity)
    : capacity_(capacity > 0 ? capacity : 1), thread_(&OrderedWorker::loop, this) {}

OrderedWorker::~OrderedWorker() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void OrderedWorker::loop() {
  while (true) {
    std::function<void()> job;
    bool skip = false;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
      skip = failed_;
    }
    changed_.notify_all();
    std::optional<std::string> failure;
    if (!skip) {
      try {
        job();
      } catch (const std::exception& e) {
        failure = e.what();
      } catch (...) {
        failure = "a job failed (not a std::exception)";
      }
    }
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
      if (failure && !failed_) {
        failed_ = true;
        error_ = *failure;
      }
    }
    changed_.notify_all();
  }
}

void OrderedWorker::post(std::function<void()> job) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || failed_; });
  if (failed_) {
    reported_ = true;
    throw std::runtime_error(error_);
  }
  queue_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void OrderedWorker::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && !busy_; });
  if (failed_ && !reported_) {
    reported_ = true;
    throw std::runtime_error(error_);
  }
}

}  // namespace gazelab
