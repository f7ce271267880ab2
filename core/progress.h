// prismesh — progress of a stage that runs long. The stage says what it is doing (its phase, a
// fraction where it knows one, or a function the ticker asks each time: TetGen's worker, which
// has no callback, is watched from outside); a ticker thread shows it with the time elapsed. On
// a terminal it is a live line rewritten in place and erased before anything else is printed;
// otherwise (a log, a pipe) a plain line every 10 s, so a batch run's log shows it is alive.
// Quiet for a stage's first second (terminal) or 10 s (log): short stages print nothing more.
// Only stderr changes: the mesh and the report do not depend on it.
#pragma once
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>
#include <thread>

namespace prismesh {

enum class ProgressMode { off, live, lines };

struct ProgressSetting {
  ProgressMode mode = ProgressMode::lines;
  double first = 10, period = 10;  // seconds before the first line, and between lines
};
// PRISMESH_PROGRESS=off|live|lines|lines:SECONDS (a line every SECONDS) if set, else live on
// a terminal (after 1 s, redrawn every 0.25 s) and lines every 10 s elsewhere. Any other value
// is an InputError naming it.
ProgressSetting progress_setting_from_environment();

class Progress {
 public:
  // For `stage`, writing to `sink`. `first` and `period`: seconds before the first line and
  // between lines (live: between redraws).
  Progress(std::ostream& sink, std::string stage, ProgressMode mode, double first, double period);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // The stream the stage prints on while it runs: it erases a live line before the text.
  std::ostream& stream() { return stream_; }
  // What the stage does now; `fraction` in [0, 1] where known, else negative.
  void phase(const std::string& what, double fraction = -1);
  // A phase the ticker asks for at each tick (empty function: back to the plain phase). It runs
  // on the ticker's thread, under the lock that setting it takes, so it may use what it
  // captured until it is cleared.
  void watch(std::function<std::string()> f);

 private:
  class Relay : public std::streambuf {
   public:
    explicit Relay(Progress& p) : p_(p) {}

   protected:
    int overflow(int c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

   private:
    Progress& p_;
  };
  void tick();
  void put(const char* s, std::streamsize n);  // to the sink (lock held)
  void erase();                                // the live line, if drawn (lock held)
  std::string line() const;                    // lock held

  std::ostream& sink_;
  const std::string stage_;
  const ProgressMode mode_;
  const double first_, period_;
  Relay relay_;
  std::ostream stream_;
  std::mutex m_;
  std::condition_variable stop_cv_;
  bool stop_ = false, drawn_ = false, at_line_start_ = true;
  std::string what_;
  double fraction_ = -1;
  std::function<std::string()> watch_;
  std::chrono::steady_clock::time_point start_;
  std::thread ticker_;
};

}  // namespace prismesh
