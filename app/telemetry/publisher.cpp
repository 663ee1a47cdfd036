// SPDX-License-Identifier: Apache-2.0
// The publisher thread: connect with backoff, publish status, discovery and the outbox,
// classify and log each failure once, and report the outbox to the daemon.
#include "app/telemetry/publisher.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include "app/telemetry/messages.h"
#include "app/telemetry/mqtt_connection.h"
#include "app/telemetry/outbox_pump.h"
#include "base/core/errno_text.h"
#include "base/log/log.h"

namespace rangefinder::telemetry {
namespace {

using namespace std::chrono_literals;

// Readings waiting this long while connected get the "not yet sent" mark; shorter waits are
// the normal round trip and would only flicker on the LCD.
constexpr auto kUnsentAfter = 2s;
constexpr auto kStopWait = 1s;

void signalFd(int fd) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(fd, &one, sizeof one);
}

void drainFd(int fd) {
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(fd, &count, sizeof count);
}

std::string where(const MqttSettings& s) {
    return s.socket.empty() ? s.host + ":" + std::to_string(s.port) : s.socket;
}

} // namespace

tl::expected<std::optional<std::string>, std::string>
readPassword(const std::string& passwordFile) {
    std::filesystem::path path = passwordFile;
    if (path.empty()) {
        // NOLINTNEXTLINE(concurrency-mt-unsafe): a start-up read; one setenv (libcamera) runs once
        const char* dir = std::getenv("CREDENTIALS_DIRECTORY");
        if (!dir || !*dir)
            return std::optional<std::string>();
        path = std::filesystem::path(dir) / "mqtt-password";
        std::error_code ec;
        if (!std::filesystem::exists(path, ec))
            return std::optional<std::string>();
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return tl::unexpected(path.string() +
                              ": cannot read the MQTT password: " + core::errnoText(errno));
    std::ostringstream text;
    text << in.rdbuf();
    std::string password = text.str();
    while (!password.empty() && (password.back() == '\n' || password.back() == '\r'))
        password.pop_back();
    return std::optional(password);
}

class Publisher::Worker {
public:
    Worker(PublisherOptions options, history::History history, int wakeFd, int statusFd)
        : o_(std::move(options)), history_(std::move(history)),
          topics_(topicsFor(o_.mqtt, o_.device)),
          pump_(history_, PumpSettings{o_.device, topics_.reading, o_.mqtt.rate, o_.mqtt.inFlight}),
          wakeFd_(wakeFd), statusFd_(statusFd), log_(log::get(log::Category::Telemetry)) {}

    void run();
    void requestStop() { stopping_ = true; }
    PublisherStatus status() const {
        std::lock_guard lock(statusMutex_);
        return status_;
    }

private:
    void connect(Clock::time_point now);
    void fail(const std::string& cause, Clock::time_point now);
    void handle(const ConnectionEvents& events, Clock::time_point now);
    void onConnected(Clock::time_point now);
    void onAck(int mid, int reason, Clock::time_point now);
    std::string lostCause(int code, const std::vector<std::string>& errors) const;
    std::string tlsCause(const std::string& detail) const;
    void healthy();
    void step(Clock::time_point now);
    int pollOnce(Clock::time_point now);
    void updateStatus(Clock::time_point now);
    void refreshWaiting();
    void shutdown();
    tl::expected<int, std::string> sendControl(const std::string& topic,
                                               const std::string& payload);

    PublisherOptions o_;
    history::History history_;
    Topics topics_;
    OutboxPump pump_;
    int wakeFd_, statusFd_;
    std::shared_ptr<spdlog::logger> log_;
    std::atomic<bool> stopping_ = false;

    std::unique_ptr<MqttConnection> conn_;
    bool connected_ = false;
    Clock::time_point attemptAt_{}, retryAt_{};
    std::vector<std::string> attemptErrors_;
    std::set<int> controlMids_;
    std::optional<int> offlineMid_;
    int failures_ = 0;
    std::string lastCause_;
    bool healthy_ = false; // a message was accepted since the last failure

    std::int64_t waiting_ = 0;
    std::optional<Clock::time_point> waitingSince_;
    mutable std::mutex statusMutex_;
    PublisherStatus status_;
};

void Publisher::Worker::connect(Clock::time_point now) {
    ConnectOptions c;
    c.host = o_.mqtt.socket.empty() ? o_.mqtt.host : o_.mqtt.socket;
    c.port = o_.mqtt.socket.empty() ? o_.mqtt.port : 0;
    c.clientId = o_.clientId.empty() ? o_.device : o_.clientId;
    c.username = o_.mqtt.username;
    c.password = o_.password;
    c.caFile = o_.mqtt.caFile;
    c.certFile = o_.mqtt.certFile;
    c.keyFile = o_.mqtt.keyFile;
    c.keepAliveS = static_cast<int>(o_.mqtt.keepAlive.count());
    c.inFlight = o_.mqtt.inFlight;
    c.willTopic = topics_.status;
    c.willPayload = std::string(kOffline);
    attemptAt_ = now;
    attemptErrors_.clear();
    auto opened = MqttConnection::open(c);
    if (!opened) {
        const std::string tls = tlsCause(opened.error());
        fail(tls.empty() ? "cannot connect to " + where(o_.mqtt) + ": " + opened.error() : tls,
             now);
        return;
    }
    conn_ = std::move(*opened);
}

void Publisher::Worker::fail(const std::string& cause, Clock::time_point now) {
    if (conn_)
        conn_->disconnect();
    conn_.reset();
    connected_ = false;
    healthy_ = false;
    ++failures_;
    const auto grown = o_.mqtt.retryMin * (1 << std::min(failures_ - 1, 16));
    const auto delay = std::min<std::chrono::seconds>(grown, o_.mqtt.retryMax);
    retryAt_ = now + delay;
    // Once per cause: a broker that stays away must not fill the journal.
    if (cause != lastCause_)
        log_->warn("MQTT: {}; retrying with backoff (next in {} s), {} unsent reading(s) kept",
                   cause, delay.count(), waiting_);
    else
        log_->debug("MQTT: {} (again; next try in {} s)", cause, delay.count());
    lastCause_ = cause;
}

// libmosquitto says which check failed only in its log lines.
std::string Publisher::Worker::tlsCause(const std::string& detail) const {
    if (detail.find("host name verification failed") != std::string::npos)
        return "TLS: the broker's certificate is not for " + o_.mqtt.host;
    if (detail.find("certificate verify failed") != std::string::npos)
        return "TLS: the broker's certificate is not signed by the CA in " + o_.mqtt.caFile;
    return {};
}

std::string Publisher::Worker::lostCause(int code, const std::vector<std::string>& errors) const {
    std::string all;
    for (const std::string& e : errors)
        all += e + "\n";
    if (std::string tls = tlsCause(all); !tls.empty())
        return tls;
    std::string why = connected_ ? "lost the connection to " + where(o_.mqtt) + ": "
                                 : "cannot connect to " + where(o_.mqtt) + ": ";
    why += errorText(code);
    for (const std::string& e : errors)
        why += "; " + e;
    return why;
}

tl::expected<int, std::string> Publisher::Worker::sendControl(const std::string& topic,
                                                              const std::string& payload) {
    auto mid = conn_->publish(topic, payload, true);
    if (mid)
        controlMids_.insert(*mid);
    return mid;
}

// The broker took a message: the connection works. Said once, and the backoff starts anew.
void Publisher::Worker::healthy() {
    if (healthy_)
        return;
    healthy_ = true;
    failures_ = 0;
    lastCause_.clear();
    log_->info("MQTT: publishing to {} as {} ({} unsent reading(s))", where(o_.mqtt), o_.device,
               waiting_);
}

void Publisher::Worker::onConnected(Clock::time_point now) {
    connected_ = true;
    log_->debug("MQTT: connected to {}", where(o_.mqtt));
    controlMids_.clear();
    pump_.restart(now);
    auto online = sendControl(topics_.status, std::string(kOnline));
    if (online && o_.mqtt.discovery)
        online = sendControl(topics_.discovery, discoveryPayload(topics_, o_.device, o_.version));
    if (!online)
        fail("cannot publish: " + online.error(), now);
}

void Publisher::Worker::onAck(int mid, int reason, Clock::time_point now) {
    if (pump_.acknowledged(mid, reason, now)) {
        if (const auto& refused = pump_.refused())
            fail("the broker refused reading " + std::to_string(refused->first) + " on " +
                     topics_.reading + ": " + reasonText(refused->second),
                 now);
        else
            healthy();
        return;
    }
    if (controlMids_.erase(mid) == 0)
        return;
    if (offlineMid_ && *offlineMid_ == mid)
        offlineMid_.reset();
    if (reason >= 0x80)
        fail("the broker refused the retained status or discovery message: " + reasonText(reason) +
                 " (does its ACL let this user write " + topics_.status + " and " +
                 topics_.discovery + "?)",
             now);
    else
        healthy();
}

void Publisher::Worker::handle(const ConnectionEvents& ev, Clock::time_point now) {
    for (const std::string& e : ev.errors) {
        log_->debug("libmosquitto: {}", e);
        attemptErrors_.push_back(e);
    }
    if (ev.connack) {
        if (*ev.connack == 0)
            onConnected(now);
        else
            fail("the broker at " + where(o_.mqtt) +
                     " refused the connection: " + reasonText(*ev.connack) +
                     (*ev.connack == 0x86 || *ev.connack == 0x87
                          ? " (check mqtt.username and the password)"
                          : ""),
                 now);
    }
    for (const auto& [mid, reason] : ev.acks)
        if (conn_)
            onAck(mid, reason, now);
    if (ev.lost && conn_)
        fail(lostCause(*ev.lost, attemptErrors_), now);
}

void Publisher::Worker::refreshWaiting() {
    if (auto n = history_.unpublishedCount())
        waiting_ = *n;
    else
        log_->error("MQTT: {}", n.error().message);
}

void Publisher::Worker::updateStatus(Clock::time_point now) {
    if (waiting_ == 0)
        waitingSince_.reset();
    else if (!waitingSince_)
        waitingSince_ = now;
    PublisherStatus s;
    s.connected = connected_;
    s.waiting = waiting_;
    s.unsent = waiting_ > 0 && (!connected_ || now - *waitingSince_ >= kUnsentAfter);
    s.sent = pump_.sent();
    bool changed = false;
    {
        std::lock_guard lock(statusMutex_);
        changed = s.connected != status_.connected || s.waiting != status_.waiting ||
                  s.unsent != status_.unsent;
        status_ = s;
    }
    if (changed)
        signalFd(statusFd_);
}

int Publisher::Worker::pollOnce(Clock::time_point now) {
    auto next = now + 500ms; // status ageing and keep-alive run at least this often
    if (!conn_)
        next = std::min(next, retryAt_);
    else if (!connected_)
        next = std::min(next, attemptAt_ + o_.mqtt.connectTimeout);
    if (auto d = pump_.nextDeadline())
        next = std::min(next, *d);
    if (waitingSince_ && waiting_ > 0)
        next = std::min(next, *waitingSince_ + kUnsentAfter);
    const int timeoutMs = static_cast<int>(std::max<std::int64_t>(
        0, std::chrono::ceil<std::chrono::milliseconds>(next - now).count()));
    pollfd fds[2] = {{wakeFd_, POLLIN, 0}, {-1, 0, 0}};
    nfds_t n = 1;
    if (conn_ && conn_->fd() >= 0) {
        fds[1] = {conn_->fd(), static_cast<short>(POLLIN | (conn_->wantWrite() ? POLLOUT : 0)), 0};
        n = 2;
    }
    ::poll(fds, n, timeoutMs);
    if (fds[0].revents & POLLIN) {
        drainFd(wakeFd_);
        pump_.poke();
        refreshWaiting();
    }
    if (conn_) {
        const bool r = n == 2 && (fds[1].revents & (POLLIN | POLLERR | POLLHUP));
        const bool w = n == 2 && (fds[1].revents & POLLOUT);
        conn_->service(r, w);
        handle(conn_->take(), Clock::now());
    }
    return 0;
}

void Publisher::Worker::step(Clock::time_point now) {
    if (!conn_ && now >= retryAt_)
        connect(now);
    if (conn_ && !connected_ && now - attemptAt_ >= o_.mqtt.connectTimeout)
        fail("no answer (CONNACK) from the broker at " + where(o_.mqtt) + " within " +
                 std::to_string(o_.mqtt.connectTimeout.count()) + " s",
             now);
    pollOnce(now);
    now = Clock::now();
    if (conn_ && connected_) {
        if (auto ok = pump_.pump(now,
                                 [this](const std::string& t, const std::string& p) {
                                     return conn_->publish(t, p, false);
                                 });
            !ok)
            fail("cannot publish: " + ok.error(), now);
    }
    if (auto marked = pump_.commitMarks(now, false); !marked)
        log_->error("MQTT: {} (the readings are sent again later)", marked.error().message);
    else if (*marked > 0)
        refreshWaiting();
    updateStatus(now);
}

void Publisher::Worker::shutdown() {
    const auto until = Clock::now() + kStopWait;
    if (conn_ && connected_) {
        if (auto mid = sendControl(topics_.status, std::string(kOffline)))
            offlineMid_ = *mid;
        while (conn_ && offlineMid_ && Clock::now() < until) {
            pollfd p{conn_->fd(), static_cast<short>(POLLIN | (conn_->wantWrite() ? POLLOUT : 0)),
                     0};
            if (p.fd < 0)
                break;
            ::poll(&p, 1, 50);
            conn_->service(p.revents & (POLLIN | POLLERR | POLLHUP), p.revents & POLLOUT);
            handle(conn_->take(), Clock::now());
        }
    }
    if (auto marked = pump_.commitMarks(Clock::now(), true); !marked)
        log_->error("MQTT: {}", marked.error().message);
    if (conn_)
        conn_->disconnect();
    conn_.reset();
}

void Publisher::Worker::run() {
    refreshWaiting();
    while (!stopping_)
        step(Clock::now());
    shutdown();
}

tl::expected<std::unique_ptr<Publisher>, std::string> Publisher::start(PublisherOptions options) {
    auto history = history::History::open(options.history);
    if (!history)
        return tl::unexpected(history.error().message);
    std::unique_ptr<Publisher> p(new Publisher());
    p->wakeFd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    p->statusFd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    if (p->wakeFd_ < 0 || p->statusFd_ < 0)
        return tl::unexpected(std::string("eventfd: ") + core::errnoText(errno));
    p->worker_ =
        std::make_unique<Worker>(std::move(options), std::move(*history), p->wakeFd_, p->statusFd_);
    p->thread_ = std::thread([w = p->worker_.get()] { w->run(); });
    return p;
}

Publisher::~Publisher() {
    stop();
    if (wakeFd_ >= 0)
        ::close(wakeFd_);
    if (statusFd_ >= 0)
        ::close(statusFd_);
}

void Publisher::wake() const {
    signalFd(wakeFd_);
}

void Publisher::takeStatusEvent() const {
    drainFd(statusFd_);
}

PublisherStatus Publisher::status() const {
    return worker_ ? worker_->status() : PublisherStatus{};
}

void Publisher::stop() {
    if (!thread_.joinable())
        return;
    worker_->requestStop();
    signalFd(wakeFd_);
    thread_.join();
}

} // namespace rangefinder::telemetry
