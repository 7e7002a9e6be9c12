// SPDX-License-Identifier: GPL-3.0-or-later
// Where the GUI thread's time goes, event by event (TELLTALE_PROFILE_EVENTS=1 in the run
// test): the time from one event's delivery to the next is charged to the first
// (receiver class, event type), idle waits in the event dispatcher excluded. Prints the
// largest totals (TELLTALE_TRACE_EVENTS=1: every event of 1 ms or more, in order;
// TELLTALE_TRACE_EVENTS_MS=0.01 lowers that bound, to see every event of a turn). A
// measuring aid only: nothing is asserted on it.
#pragma once
#include <QAbstractEventDispatcher>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QMetaEnum>
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace telltale::test {

class EventProfile : public QObject {
 public:
  EventProfile() {
    since_.start();
    QCoreApplication::instance()->installEventFilter(this);
    auto* d = QAbstractEventDispatcher::instance();
    connect(d, &QAbstractEventDispatcher::aboutToBlock, this, [this] { close(); });
    connect(d, &QAbstractEventDispatcher::awake, this, [this] { clock_.invalidate(); });
  }
  ~EventProfile() override { QCoreApplication::instance()->removeEventFilter(this); }

  void print(int rows = 12) const {
    std::vector<std::pair<std::string, Cost>> v(costs_.begin(), costs_.end());
    std::sort(v.begin(), v.end(),
              [](const auto& a, const auto& b) { return a.second.total_ms > b.second.total_ms; });
    std::fprintf(stderr, "GUI thread by event (receiver, type): count, total ms, max ms\n");
    for (int k = 0; k < rows && k < static_cast<int>(v.size()); ++k) {
      std::fprintf(stderr, "  %-48s %6d %9.1f %8.1f\n", v[k].first.c_str(), v[k].second.count,
                   v[k].second.total_ms, v[k].second.max_ms);
    }
  }

 protected:
  bool eventFilter(QObject* receiver, QEvent* e) override {
    close();
    current_ = std::string(receiver->metaObject()->className()) + " " +
               QMetaEnum::fromType<QEvent::Type>().valueToKey(e->type());
    clock_.start();
    return false;
  }

 private:
  struct Cost {
    int count = 0;
    double total_ms = 0.0, max_ms = 0.0;
  };
  void close() {
    if (!clock_.isValid()) return;
    const double ms = clock_.nsecsElapsed() * 1e-6;
    if (trace_ && ms >= trace_ms_)
      std::fprintf(stderr, "%10.1f ms  %-48s %7.1f ms\n", since_.nsecsElapsed() * 1e-6, current_.c_str(), ms);
    Cost& c = costs_[current_];
    ++c.count;
    c.total_ms += ms;
    c.max_ms = std::max(c.max_ms, ms);
    clock_.invalidate();
  }
  std::map<std::string, Cost> costs_;
  std::string current_;
  QElapsedTimer clock_, since_;
  bool trace_ = qEnvironmentVariableIsSet("TELLTALE_TRACE_EVENTS");  // each event of 1 ms or more, in order
  double trace_ms_ = qEnvironmentVariableIsSet("TELLTALE_TRACE_EVENTS_MS")
                         ? qEnvironmentVariable("TELLTALE_TRACE_EVENTS_MS").toDouble()
                         : 1.0;
};

}  // namespace telltale::test
