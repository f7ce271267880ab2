// prismesh — a rank's part server (part_server.h).
#include "plugins/tetgen_fill/part_server.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <list>
#include <map>
#include <thread>

#include "core/errors.h"
#include "core/ranks.h"
#include "plugins/tetgen_fill/tetgen_job.h"

namespace prismesh {
namespace {

struct Running {
  int tag;
  std::unique_ptr<WorkerProcess> worker;
};

class Server {
 public:
  // Handles what rank 0 sent, if anything; false once it said stop.
  bool take_message() {
    int tag = 0;
    if (!message_waits(0, -1, &tag)) return true;
    idle_ = false;
    const Message m = receive_message(0, tag);
    if (tag == stop_tag) return false;
    if (tag == cancel_tag) {
      const auto it = running_.find(m.word);
      if (it != running_.end()) {
        ::kill(it->second.worker->pid(), SIGKILL);
        reply(it);
      }
      return true;
    }
    const int in = bytes_file(m.bytes, "prismesh-tetgen-input");
    try {
      running_.emplace(m.word, Running{tag, std::make_unique<WorkerProcess>(in)});
    } catch (const Error&) {  // the worker could not start: a part that failed at once
      replies_.emplace_back(0, tag, static_cast<std::uint64_t>(W_EXITCODE(1, 0)),
                            std::vector<char>{});
    }
    ::close(in);
    return true;
  }

  // Sends back the parts whose workers have ended.
  void reply_ended() {
    for (auto it = running_.begin(); it != running_.end();) {
      const auto next = std::next(it);
      if (it->second.worker->ended(false)) reply(it), idle_ = false;
      it = next;
    }
    replies_.remove_if([](Outgoing& o) { return o.sent(); });
  }

  bool idle() {
    const bool was = idle_;
    idle_ = true;
    return was;
  }

 private:
  void reply(std::map<std::uint64_t, Running>::iterator it) {
    WorkerProcess& w = *it->second.worker;
    w.ended(true);
    replies_.emplace_back(0, it->second.tag, static_cast<std::uint64_t>(w.status()),
                          file_bytes(w.output_fd()));
    running_.erase(it);
  }

  std::map<std::uint64_t, Running> running_;
  std::list<Outgoing> replies_;
  bool idle_ = true;
};

}  // namespace

int serve_parts() {
  Server s;
  while (s.take_message()) {
    s.reply_ended();
    if (s.idle()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return 0;
}

}  // namespace prismesh
