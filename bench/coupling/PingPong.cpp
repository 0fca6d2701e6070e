// A plain two-process DDS ping-pong of the coupling payload: the baseline the coupler's
// per-exchange time is compared with (bench/coupling/coupling_overhead.sh).
//
//   railcosim_pingpong --role pong --run-id R [--domain N --transport shm|udp]
//   railcosim_pingpong --role ping --run-id R --count 5000 --bodies 3 [...]
//
// ping writes a BodyKinematics sample; pong answers from its listener with an AeroLoads sample
// of the same body count; ping waits for it and records the round trip. Same QoS as the
// coupling data topics (common/dds/Participant.cpp). Prints "median_us p99_us count".
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "Railcosim.h"
#include "common/dds/DdsError.hpp"
#include "common/dds/Participant.hpp"

namespace fdds = eprosima::fastdds::dds;
using railcosim::dds::Participant;
using railcosim::dds::TopicKind;

namespace {

/// Pong side: answers every ping from the listener thread, or (--answer main) queues it for the
/// main thread as the solver nodes do, which adds one thread hand-off per round trip.
class Ponger final : public fdds::DataReaderListener {
 public:
  Ponger(fdds::DataWriter* w, bool onListener) : writer_(w), onListener_(onListener) {}
  void on_data_available(fdds::DataReader* r) override {
    railcosim::msg::BodyKinematics in;
    fdds::SampleInfo info;
    while (r->take_next_sample(&in, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (onListener_) {
        answer(in);
      } else {
        std::lock_guard<std::mutex> lock(m_);
        queue_.push_back(in);
        cv_.notify_all();
      }
    }
  }
  /// Main-thread loop of --answer main: answers queued pings until the last one or the deadline.
  void serve(std::chrono::steady_clock::time_point until) {
    std::unique_lock<std::mutex> lock(m_);
    while (!done && std::chrono::steady_clock::now() < until) {
      if (!cv_.wait_until(lock, until, [&] { return !queue_.empty(); })) break;
      const railcosim::msg::BodyKinematics in = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      answer(in);
      lock.lock();
    }
  }
  std::atomic<bool> done{false};

 private:
  void answer(const railcosim::msg::BodyKinematics& in) {
    railcosim::msg::AeroLoads out;
    out.header(in.header());
    out.bodies().resize(in.bodies().size());
    for (std::size_t b = 0; b < in.bodies().size(); ++b) {
      out.bodies()[b].body(static_cast<uint32_t>(b));
      out.bodies()[b].force()[2] = -in.bodies()[b].acc()[2];
    }
    writer_->write(&out);
    if (in.header().iteration() == 0xFFFFFFFEu) done = true;
  }

  fdds::DataWriter* writer_;
  bool onListener_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<railcosim::msg::BodyKinematics> queue_;
};

/// Ping side: the listener records the answer's step and notifies the waiting main thread.
class Pinger final : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* r) override {
    railcosim::msg::AeroLoads in;
    fdds::SampleInfo info;
    while (r->take_next_sample(&in, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(m);
      last = in.header().step();
      cv.notify_all();
    }
  }
  std::mutex m;
  std::condition_variable cv;
  long last = -1;
};

/// Pong role: answers pings until the last one (or 5 minutes); the exit code.
int runPong(Participant& p, fdds::Topic* pingTopic, fdds::Topic* pongTopic, bool onListener) {
  fdds::DataWriter* w = p.publisher()->create_datawriter(pongTopic, p.writerQos(TopicKind::Data));
  Ponger ponger(w, onListener);
  fdds::DataReader* r =
      p.subscriber()->create_datareader(pingTopic, p.readerQos(TopicKind::Data), &ponger);
  if (w == nullptr || r == nullptr) throw railcosim::dds::DdsError("pong entities");
  const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  if (!onListener) {
    ponger.serve(until);
  } else {
    while (!ponger.done && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  r->set_listener(nullptr);
  return ponger.done ? 0 : 1;
}

/// Waits up to 30 s until the ping writer and reader both matched the pong side.
bool matchPeer(fdds::DataWriter* w, fdds::DataReader* r) {
  fdds::PublicationMatchedStatus pm;
  fdds::SubscriptionMatchedStatus sm;
  const auto matchUntil = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    w->get_publication_matched_status(pm);
    r->get_subscription_matched_status(sm);
  } while ((pm.current_count < 1 || sm.current_count < 1) &&
           std::chrono::steady_clock::now() < matchUntil);
  return pm.current_count >= 1 && sm.current_count >= 1;
}

/// Ping role: `count` timed round trips after a warm-up; prints "median_us p99_us count".
int runPing(Participant& p, fdds::Topic* pingTopic, fdds::Topic* pongTopic,
            const std::string& runId, int count, int bodies) {
  fdds::DataWriter* w = p.publisher()->create_datawriter(pingTopic, p.writerQos(TopicKind::Data));
  Pinger pinger;
  fdds::DataReader* r =
      p.subscriber()->create_datareader(pongTopic, p.readerQos(TopicKind::Data), &pinger);
  if (w == nullptr || r == nullptr) throw railcosim::dds::DdsError("ping entities");
  if (!matchPeer(w, r)) {
    std::cerr << "railcosim_pingpong: no pong peer matched within 30 s\n";
    return 1;
  }
  railcosim::msg::BodyKinematics out;
  out.header().run_id(runId);
  out.bodies().resize(static_cast<std::size_t>(bodies));
  std::vector<double> rtt;
  const int warmup = 200;
  for (int i = 0; i < count + warmup; ++i) {
    out.header().step(static_cast<uint32_t>(i));
    out.header().iteration(i + 1 == count + warmup ? 0xFFFFFFFEu : 0u);
    for (auto& b : out.bodies()) b.acc()[2] = i * 1e-3;
    const auto t0 = std::chrono::steady_clock::now();
    w->write(&out);
    std::unique_lock<std::mutex> lock(pinger.m);
    if (!pinger.cv.wait_for(lock, std::chrono::seconds(5), [&] { return pinger.last == i; })) {
      std::cerr << "railcosim_pingpong: no answer to ping " << i << " within 5 s\n";
      return 1;
    }
    if (i >= warmup) {
      rtt.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  r->set_listener(nullptr);
  std::sort(rtt.begin(), rtt.end());
  std::cout << rtt[rtt.size() / 2] << " " << rtt[rtt.size() * 99 / 100] << " " << rtt.size()
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"railcosim DDS ping-pong baseline"};
  std::string role, runId, transport = "shm", answerOn = "listener";
  int domain = 0, count = 5000, bodies = 3;
  cli.add_option("--role", role, "ping | pong")->required()->check(CLI::IsMember({"ping", "pong"}));
  cli.add_option("--run-id", runId, "partition")->required();
  cli.add_option("--domain", domain)->check(CLI::Range(0, 232));
  cli.add_option("--transport", transport)->check(CLI::IsMember({"shm", "udp"}));
  cli.add_option("--answer", answerOn, "pong answers on the listener thread or the main thread")
      ->check(CLI::IsMember({"listener", "main"}));
  cli.add_option("--count", count)->check(CLI::Range(10, 10000000));
  cli.add_option("--bodies", bodies)->check(CLI::Range(1, 32));
  CLI11_PARSE(cli, argc, argv);
  try {
    railcosim::dds::DdsSettings s;
    s.domainId = domain;
    s.transport = railcosim::dds::parseTransport(transport);
    s.runId = runId;
    Participant p(s, "pingpong-" + role);
    auto* pingTopic = p.topic<railcosim::msg::BodyKinematics>("bench/ping");
    auto* pongTopic = p.topic<railcosim::msg::AeroLoads>("bench/pong");
    if (role == "pong") return runPong(p, pingTopic, pongTopic, answerOn == "listener");
    return runPing(p, pingTopic, pongTopic, runId, count, bodies);
  } catch (const std::exception& e) {
    std::cerr << "railcosim_pingpong: error: " << e.what() << "\n";
    return 1;
  }
}
