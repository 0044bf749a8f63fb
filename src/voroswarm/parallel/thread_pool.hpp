#pragma once
// A fixed set of threads that share out index ranges. Work is handed out in chunks of consecutive
// indices; which thread runs a chunk is left to chance, so a task must write only what belongs to
// its indices (and to its worker's scratch): then the results, and any sum the caller forms from
// them afterwards in index order, are the same bytes for any number of threads.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace voroswarm::parallel {

/// Threads to use for a request of `requested` (0: every core of this machine), at least 1.
std::size_t thread_count(std::size_t requested);

class ThreadPool {
 public:
  /// `threads` threads in all (0: every core), the calling thread included: threads − 1 workers.
  explicit ThreadPool(std::size_t threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Threads that run chunks, the caller included; worker indices run over [0, size()).
  std::size_t size() const { return workers_.size() + 1; }

  /// task(begin, end, worker) for consecutive chunks [begin, end) of at most `grain` indices that
  /// cover [0, count) once, on every thread of the pool, the caller's included (worker 0); returns
  /// when all have run. An exception thrown by a task is rethrown here (the first one; chunks not
  /// yet started are then skipped). Not reentrant: a task must not call the pool.
  template <class Task>
  void for_each_chunk(std::size_t count, std::size_t grain, Task&& task) {
    auto call = [](void* context, std::size_t begin, std::size_t end, std::size_t worker) {
      (*static_cast<std::remove_reference_t<Task>*>(context))(begin, end, worker);
    };
    run(count, grain == 0 ? 1 : grain, call, &task);
  }

 private:
  using Call = void (*)(void*, std::size_t, std::size_t, std::size_t);
  struct Job {
    Call call = nullptr;
    void* context = nullptr;
    std::size_t count = 0, grain = 1;
  };

  void run(std::size_t count, std::size_t grain, Call call, void* context);
  void work_on_job(std::size_t worker);
  void worker_loop(std::size_t worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Job job_;
  std::size_t generation_ = 0;  // bumped per job, under mutex_
  std::size_t busy_ = 0;        // workers still on the current job, under mutex_
  bool stopping_ = false;
  std::atomic<std::size_t> next_{0};  // first index not yet handed out
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;  // the first task exception, under mutex_
};

/// pool->for_each_chunk(...), or the whole range as one chunk on this thread (worker 0) when
/// there is no pool.
template <class Task>
void for_each_chunk(ThreadPool* pool, std::size_t count, std::size_t grain, Task&& task) {
  if (pool != nullptr && pool->size() > 1 && count > grain) {
    pool->for_each_chunk(count, grain, task);
  } else if (count > 0) {
    task(std::size_t{0}, count, std::size_t{0});
  }
}

/// Threads a caller with this pool (or none) has: its scratch needs one slot per worker.
inline std::size_t workers_of(const ThreadPool* pool) { return pool != nullptr ? pool->size() : 1; }

}  // namespace voroswarm::parallel
