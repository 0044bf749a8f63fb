#include "voroswarm/parallel/thread_pool.hpp"

#include <algorithm>

namespace voroswarm::parallel {

std::size_t thread_count(std::size_t requested) {
  if (requested > 0) return requested;
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

ThreadPool::ThreadPool(std::size_t threads) {
  const std::size_t total = thread_count(threads);
  workers_.reserve(total - 1);
  for (std::size_t w = 1; w < total; ++w) workers_.emplace_back([this, w] { worker_loop(w); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::work_on_job(std::size_t worker) {
  const Job job = job_;  // stable while the job runs: run() waits for every worker
  while (!failed_.load(std::memory_order_relaxed)) {
    const std::size_t begin = next_.fetch_add(job.grain, std::memory_order_relaxed);
    if (begin >= job.count) break;
    try {
      job.call(job.context, begin, std::min(job.count, begin + job.grain), worker);
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
}

void ThreadPool::worker_loop(std::size_t worker) {
  std::size_t seen = 0;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    work_on_job(worker);
    bool last;
    {
      const std::lock_guard lock(mutex_);
      last = --busy_ == 0;
    }
    if (last) done_.notify_one();
  }
}

void ThreadPool::run(std::size_t count, std::size_t grain, Call call, void* context) {
  if (count == 0) return;
  {
    const std::lock_guard lock(mutex_);
    job_ = Job{call, context, count, grain};
    next_.store(0, std::memory_order_relaxed);
    failed_.store(false, std::memory_order_relaxed);
    error_ = nullptr;
    busy_ = workers_.size();
    ++generation_;
  }
  wake_.notify_all();
  work_on_job(0);
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace voroswarm::parallel
