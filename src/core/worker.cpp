#include "gazelab/core/worker.hpp"

#include <stdexcept>

namespace gazelab {

OrderedWorker::OrderedWorker(size_t capacity) : capacity_(capacity), thread_(&OrderedWorker::loop, this) {}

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
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    changed_.notify_all();
    std::string failure;
    if (error_.empty()) {  // (read without the lock: only this thread writes it)
      try {
        job();
      } catch (const std::exception& e) {
        failure = e.what();
      }
    }
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
      if (!failure.empty() && error_.empty()) error_ = failure;
    }
    changed_.notify_all();
  }
}

void OrderedWorker::rethrow() {
  if (!error_.empty()) throw std::runtime_error(error_);
}

void OrderedWorker::post(std::function<void()> job) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || !error_.empty(); });
  rethrow();
  queue_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void OrderedWorker::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && !busy_; });
  rethrow();
}

}  // namespace gazelab
