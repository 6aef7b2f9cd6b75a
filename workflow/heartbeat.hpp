#pragma once
// A line now and then while a long in-process job runs (adem validate's depositions): `beat` is called with the
// elapsed wall time every `interval` until the Heartbeat is destroyed, from a thread of its own. Destruction does not
// wait for the next beat (only for one in progress to return); `beat` must not throw.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace adem::workflow {

class Heartbeat {
 public:
  Heartbeat(std::chrono::milliseconds interval, std::function<void(double elapsed_s)> beat)
      : thread_([this, interval, beat = std::move(beat)] {
          const auto t0 = std::chrono::steady_clock::now();
          std::unique_lock<std::mutex> lock(m_);
          while (!cv_.wait_for(lock, interval, [this] { return stop_; })) {
            lock.unlock();  // the beat runs without the lock: the destructor can set stop_ meanwhile
            beat(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            lock.lock();
          }
        }) {}
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;
  ~Heartbeat() {
    {
      const std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;  // last: started after the members it uses
};

}  // namespace adem::workflow
