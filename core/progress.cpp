// prismesh — progress lines of long stages (progress.h).
#include "core/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/errors.h"
#include "core/io/input_file.h"

namespace prismesh {

ProgressSetting progress_setting_from_environment() {
  const char* e = std::getenv("PRISMESH_PROGRESS");
  const std::string v = e ? e : ::isatty(2) ? "live" : "lines";
  if (v == "off") return {ProgressMode::off, 0, 0};
  if (v == "live") return {ProgressMode::live, 1, 0.25};
  if (v == "lines") return {ProgressMode::lines, 10, 10};
  double s = 0;
  if (v.rfind("lines:", 0) == 0 && parse_real(v.substr(6), s) && s >= 0.01 && s <= 86400)
    return {ProgressMode::lines, s, s};
  throw InputError(
      "PRISMESH_PROGRESS",
      "expected off, live, lines or lines:SECONDS (0.01 to 86400), got " + quote_token(v));
}

Progress::Progress(std::ostream& sink, std::string stage, ProgressMode mode, double first,
                   double period)
    : sink_(sink),
      stage_(std::move(stage)),
      mode_(mode),
      first_(first),
      period_(period),
      relay_(*this),
      stream_(&relay_),
      start_(std::chrono::steady_clock::now()) {
  if (mode_ != ProgressMode::off) ticker_ = std::thread([this] { tick(); });
}

Progress::~Progress() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  stop_cv_.notify_all();
  if (ticker_.joinable()) ticker_.join();
  std::lock_guard<std::mutex> lock(m_);
  erase();
  sink_.flush();
}

void Progress::phase(const std::string& what, double fraction) {
  std::lock_guard<std::mutex> lock(m_);
  what_ = what, fraction_ = fraction;
}

void Progress::watch(std::function<std::string()> f) {
  std::lock_guard<std::mutex> lock(m_);
  watch_ = std::move(f);
}

std::string Progress::line() const {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string what = watch_ ? watch_() : what_;
  if (what.empty()) what = "running";
  char tail[64];
  if (fraction_ >= 0 && !watch_)
    std::snprintf(tail, sizeof tail, ", %.0f%%", 100 * std::min(fraction_, 1.0));
  else
    tail[0] = 0;
  char time[32];
  std::snprintf(time, sizeof time, period_ < 10 ? " (%.1f s)" : " (%.0f s)", s);
  return "      ... " + stage_ + ": " + what + tail + time;
}

// A sink with no buffer (a log that discards) takes nothing.
void Progress::put(const char* s, std::streamsize n) {
  if (std::streambuf* b = sink_.rdbuf()) b->sputn(s, n);
}

void Progress::erase() {
  if (!drawn_) return;
  put("\r\033[K", 4);
  drawn_ = false;
}

// A live line is drawn only between the stage's lines (never into one it has begun) and cut to
// the terminal's width, so that "\r" returns to its start.
void Progress::tick() {
  std::unique_lock<std::mutex> lock(m_);
  for (double next = first_;; next += period_) {
    const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(next));
    if (stop_cv_.wait_until(lock, due, [this] { return stop_; })) return;
    if (!at_line_start_) continue;
    std::string text = line();
    if (mode_ == ProgressMode::live) {
      winsize w{};
      const size_t width = ::ioctl(2, TIOCGWINSZ, &w) == 0 && w.ws_col > 1 ? w.ws_col - 1 : 79;
      if (text.size() > width) text.resize(width);
      text = "\r" + text + "\033[K";
      drawn_ = true;
    } else {
      text += "\n";
    }
    put(text.data(), static_cast<std::streamsize>(text.size()));
    sink_.flush();
  }
}

int Progress::Relay::overflow(int c) {
  if (c == traits_type::eof()) return 0;
  std::lock_guard<std::mutex> lock(p_.m_);
  p_.erase();
  p_.at_line_start_ = c == '\n';
  const char ch = static_cast<char>(c);
  p_.put(&ch, 1);
  return c;
}

std::streamsize Progress::Relay::xsputn(const char* s, std::streamsize n) {
  if (n <= 0) return 0;
  std::lock_guard<std::mutex> lock(p_.m_);
  p_.erase();
  p_.at_line_start_ = s[n - 1] == '\n';
  p_.put(s, n);
  return n;
}

int Progress::Relay::sync() {
  std::lock_guard<std::mutex> lock(p_.m_);
  return p_.sink_.rdbuf() ? p_.sink_.rdbuf()->pubsync() : 0;
}

}  // namespace prismesh
