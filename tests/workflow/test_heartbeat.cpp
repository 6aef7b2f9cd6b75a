// The heartbeat of long in-process jobs (workflow/heartbeat.hpp): it beats while alive, with a growing elapsed
// time, and not once after it is destroyed.
#include <catch2/catch.hpp>
#include <atomic>
#include <chrono>
#include <thread>

#include "workflow/heartbeat.hpp"

TEST_CASE("a heartbeat beats until it is destroyed and not after", "[heartbeat]") {
  std::atomic<int> beats{0};
  std::atomic<double> last{0.0};
  bool growing = true;
  {
    adem::workflow::Heartbeat hb(std::chrono::milliseconds(1), [&](double elapsed_s) {
      if (elapsed_s < last.load()) growing = false;
      last = elapsed_s;
      ++beats;
    });
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (beats < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const int at_stop = beats;
  CHECK(at_stop >= 3);
  CHECK(growing);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK(beats == at_stop);
}

TEST_CASE("a heartbeat destroyed before its first interval never beats", "[heartbeat]") {
  std::atomic<int> beats{0};
  { adem::workflow::Heartbeat hb(std::chrono::hours(1), [&](double) { ++beats; }); }
  CHECK(beats == 0);
}
