#include "tools/cli/sweep_progress.h"

#include <unistd.h>

namespace wmr {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

}  // namespace

SweepProgress::SweepProgress(std::string name, std::uint64_t total, std::uint64_t already_done,
                             std::FILE* out)
    : name_(std::move(name)),
      total_(total),
      resumed_(already_done),
      out_(out),
      terminal_(out != nullptr && ::isatty(::fileno(out)) != 0),
      started_(std::chrono::steady_clock::now()),
      last_draw_(started_) {
  if (out_ == nullptr) return;
  if (resumed_ > 0) {
    std::fprintf(out_, "wmrsim: sweep %s: %llu of %llu runs already done, resuming\n",
                 name_.c_str(), static_cast<unsigned long long>(resumed_),
                 static_cast<unsigned long long>(total_));
  }
  draw(true);
}

void SweepProgress::run_finished(bool failed) {
  ++done_;
  if (failed) ++failed_;
  draw(false);
}

void SweepProgress::tick() { draw(false); }

void SweepProgress::finish() {
  if (out_ == nullptr) return;
  draw(true);
  if (terminal_) std::fputc('\n', out_);
  std::fflush(out_);
}

void SweepProgress::draw(bool force) {
  if (out_ == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  const std::uint64_t finished = resumed_ + done_;
  const std::uint64_t tenth = total_ == 0 ? 10 : finished * 10 / total_;
  if (!force) {
    if (terminal_ && since_draw < 0.2) return;
    if (!terminal_ && tenth == last_reported_tenth_ && since_draw < 30.0) return;
  }
  last_draw_ = now;
  last_reported_tenth_ = tenth;
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const std::string eta =
      done_ == 0 ? "--:--" : clock_text(static_cast<double>(total_ - finished) / rate);
  char line[256];
  std::snprintf(line, sizeof line, "%llu/%llu runs, %llu failed, %.1f runs/min, ETA %s",
                static_cast<unsigned long long>(finished), static_cast<unsigned long long>(total_),
                static_cast<unsigned long long>(failed_), rate * 60.0, eta.c_str());
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = total_ == 0 ? kWidth : static_cast<int>(finished * kWidth / total_);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(out_, "\r%s [%s] %s\x1b[K", name_.c_str(), bar.c_str(), line);
  } else {
    std::fprintf(out_, "wmrsim: sweep %s: %s\n", name_.c_str(), line);
  }
  std::fflush(out_);
}

}  // namespace wmr
