// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/run_controller.h"

#include <pthread.h>
#include <QMetaObject>
#include <QStringList>
#include <chrono>
#include <cstdio>

#include "core/validation.h"
#include "viz/overlays_from_snapshot.h"
#include "viz/snapshot_scene.h"

namespace telltale::app {
namespace {

// The validator's problems one a line, as gui::refusal_message words them.
QString problem_lines(const std::vector<std::string>& problems) {
  QStringList lines;
  for (const std::string& p : problems) lines << QString::fromStdString(p);
  return lines.join(QLatin1Char('\n'));
}

}  // namespace

RunController::RunController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<coupling::Termination>("telltale::coupling::Termination");
}

RunController::~RunController() {
  cancel();                                 // also wakes a paused worker
  if (thread_ != nullptr) thread_->wait();  // the runner stops within one step
}

bool RunController::running() const {
  return thread_ != nullptr && thread_->isRunning();
}

bool RunController::start(const coupling::Case& c, QString* error) {
  if (running()) {
    if (error != nullptr) *error = tr("A run is already going on; cancel it first.");
    return false;
  }
  std::shared_ptr<coupling::Runner> runner;
  try {
    runner = std::make_shared<coupling::Runner>(c);  // validates the case
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  if (thread_ != nullptr) thread_->wait();  // no worker runs from here on: the members are ours
  {
    std::lock_guard<std::mutex> lock(history_mutex_);
    history_.clear();
    marks_.clear();
  }
  mailbox_.take();  // drop a frame of the previous run not yet shown
  cancel_.reset();
  max_steps_ = runner->max_steps();  // the Runner's budget (structure_iterations for structure-only)
  case_ = c;
  applied_case_ = c;
  case_index_ = 0;
  runner_ = runner;
  launch(std::move(runner), std::nullopt);
  return true;
}

void RunController::launch(std::shared_ptr<coupling::Runner> runner, std::optional<TrimRequest> first) {
  thread_.reset();  // joins the previous worker
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    accepting_ = true;
    runner_usable_ = false;
    pause_ = false;
    request_.reset();
  }
  const int generation = ++generation_;
  thread_ = std::make_unique<Worker>([this, runner, first, generation] { work(runner, first, generation); });
}

RunController::Worker::Worker(std::function<void()> body)
    : thread_([this, body = std::move(body)] {
        pthread_setname_np(pthread_self(), "telltale-run");
        body();
        running_ = false;
      }) {}

void RunController::Worker::wait() {
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void RunController::cancel() {
  cancel_.request_cancel();
  { const std::lock_guard<std::mutex> lock(control_mutex_); }  // a waiting worker sees the flag after notify
  wake_.notify_all();
}

void RunController::pause() {
  std::lock_guard<std::mutex> lock(control_mutex_);
  if (accepting_) pause_ = true;
}

void RunController::resume() {
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    pause_ = false;
  }
  wake_.notify_all();
}

bool RunController::pause_requested() const {
  std::lock_guard<std::mutex> lock(control_mutex_);
  return pause_;
}

bool RunController::can_continue() const {
  std::lock_guard<std::mutex> lock(control_mutex_);
  return accepting_ || (runner_ != nullptr && runner_usable_);
}

void RunController::release_runner() {
  if (running()) return;
  runner_.reset();
  std::lock_guard<std::mutex> lock(control_mutex_);
  runner_usable_ = false;
}

void RunController::clear() {
  cancel();
  if (thread_ != nullptr) thread_->wait();
  ++generation_;  // the ended worker's queued finished() is dropped
  {
    std::lock_guard<std::mutex> lock(history_mutex_);
    history_.clear();
    marks_.clear();
  }
  mailbox_.take();
  runner_.reset();
  max_steps_ = 0;
  std::lock_guard<std::mutex> lock(control_mutex_);
  runner_usable_ = false;
  accepting_ = false;
  pause_ = false;
  request_.reset();
}

bool RunController::apply_trim(const std::vector<coupling::SailTrim>& trims,
                               const geometry::RigAttitude& attitude, const wind::WindSpec& wind,
                               QString* error) {
  auto fail = [error](const QString& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (runner_ == nullptr) return fail(tr("No run to continue: press Run first."));
  coupling::Case next = case_;
  next.trims = trims;
  next.attitude = attitude;
  next.wind = wind;
  const Validator v = next.validate();
  if (!v.ok()) return fail(problem_lines(v.problems()));
  TrimRequest request{trims, attitude, wind};
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    if (accepting_) {  // the worker applies it at the end of the current step (latest request wins)
      request_ = std::move(request);
      pause_ = false;
      case_ = std::move(next);
      wake_.notify_all();
      return true;
    }
    if (!runner_usable_)
      return fail(tr("The last run ended with a failure and cannot be continued; press Run."));
  }
  case_ = std::move(next);
  cancel_.reset();
  launch(runner_, std::move(request));
  return true;
}

void RunController::post(std::function<void()> gui_call) {
  {
    const std::lock_guard<std::mutex> lock(posted_mutex_);
    posted_.push_back(std::move(gui_call));
  }
  QMetaObject::invokeMethod(this, "run_posted", Qt::QueuedConnection);
}

void RunController::run_posted() {
  std::deque<std::function<void()>> calls;
  {
    const std::lock_guard<std::mutex> lock(posted_mutex_);
    calls.swap(posted_);
  }
  for (auto& call : calls) call();  // an earlier wake-up may have run them all: then none
}

void RunController::work(std::shared_ptr<coupling::Runner> runner, std::optional<TrimRequest> request,
                         int generation) {
  // Worker thread: the runner, the snapshot copies and the scene building all live here.
  coupling::Termination termination = coupling::Termination::kAborted;
  QString message;
  bool usable = true;
  for (;;) {
    const Applied applied = request ? apply_on_worker(*runner, *request, &message) : Applied::kApplied;
    if (applied == Applied::kFailed) {
      usable = false;
    } else if (applied == Applied::kRefused) {
      // The runner is as it was (Runner::apply_trim): the run waits, paused at its last
      // step, for Continue (its last trim runs on), another trim, or Cancel.
      std::unique_lock<std::mutex> lock(control_mutex_);
      request.reset();
      pause_ = true;
      const int step = runner->steps_taken();
      post([this, message, step, generation] {
        if (generation != generation_) return;
        emit paused(step);
        emit trim_refused(message);  // last: its words stay on the status bar
      });
      wake_.wait(lock, [this] { return !pause_ || request_.has_value() || cancel_.cancel_requested(); });
      pause_ = false;
      request = std::move(request_);
      request_.reset();
      post([this] { emit resumed(); });
      continue;  // the new trim, or run() from the unchanged state (cancelled: it ends at once)
    } else {
      const coupling::RunSummary summary = runner->run(
          [this](const coupling::StepRecord&, const coupling::Runner& r) { return on_step(r); }, &cancel_);
      termination = summary.termination;
      message = QString::fromStdString(summary.message);
      usable = termination != coupling::Termination::kDiverged &&
               termination != coupling::Termination::kStructureFailed;
    }
    std::lock_guard<std::mutex> lock(control_mutex_);
    request = std::move(request_);
    request_.reset();
    // A trim asked for while the last step ran (the run may have converged meanwhile) continues.
    if (request && usable && termination != coupling::Termination::kCancelled) continue;
    accepting_ = false;
    pause_ = false;
    runner_usable_ = usable;
    break;
  }
  post([this, termination, message, generation] {
    if (generation == generation_) emit finished(termination, message);  // else a newer worker continues
  });
}

RunController::Applied RunController::apply_on_worker(coupling::Runner& runner, const TrimRequest& request,
                                                      QString* error) {
  try {
    runner.apply_trim(request.trims, request.attitude, request.wind);
  } catch (const ValidationError& e) {  // sails that touch, say: refused, the runner as it was
    *error = problem_lines(e.problems());
    return Applied::kRefused;
  } catch (const std::exception& e) {
    *error = tr("The trim was not applied: %1").arg(QString::fromStdString(e.what()));
    return Applied::kFailed;
  }
  TrimMark mark;
  mark.case_index = ++case_index_;
  mark.after_step = runner.steps_taken();
  {
    std::lock_guard<std::mutex> lock(history_mutex_);
    mark.first_frame = static_cast<int>(history_.size());
    marks_.push_back(mark);
  }
  max_steps_ = runner.max_steps();  // apply_trim gave a fresh step budget
  const int limit = max_steps_.load();
  post([this, mark, limit, request] {
    applied_case_.trims = request.trims;
    applied_case_.attitude = request.attitude;
    applied_case_.wind = request.wind;
    emit trim_applied(mark, limit);
  });
  return Applied::kApplied;
}

CallbackResult RunController::on_step(const coupling::Runner& runner) {
  static const bool profile = qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES");
  const auto t0 = std::chrono::steady_clock::now();
  auto frame = std::make_shared<RunFrame>();
  frame->snapshot = std::make_shared<const coupling::Snapshot>(runner.snapshot());
  const auto t1 = std::chrono::steady_clock::now();
  frame->scene = viz::scene_from_snapshot(*frame->snapshot);
  const auto t2 = std::chrono::steady_clock::now();
  viz::OverlayOptions overlay_options;
  if (const aero::UnsteadySolver* solver = runner.aero_solver()) {
    overlay_options.onset = &solver->onset_flow();  // the wind arrow: the lattice's own onset flow
    if (frame->snapshot->aero)
      overlay_options.reference_force_N =
          frame->snapshot->aero->reference_dynamic_pressure_Pa * solver->reference_area_m2();
  }
  overlay_options.mast = runner.current_case().mast;
  frame->overlays = viz::overlays_from_snapshot(*frame->snapshot, overlay_options);
  if (profile) {
    const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    const auto t3 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "worker step %d: snapshot %.1f ms, scene %.1f ms, overlays %.1f ms\n",
                 frame->snapshot->record.step, ms(t0, t1), ms(t1, t2), ms(t2, t3));
  }
  frame->case_index = case_index_;
  {
    std::lock_guard<std::mutex> lock(history_mutex_);
    frame->index = static_cast<int>(history_.size());
    history_.push_back(frame);
  }
  // One queued notification at most; the GUI takes whatever is newest when it runs.
  if (mailbox_.post(frame)) QMetaObject::invokeMethod(this, "deliver", Qt::QueuedConnection);

  std::unique_lock<std::mutex> lock(control_mutex_);
  auto released = [this] { return !pause_ || request_.has_value() || cancel_.cancel_requested(); };
  if (!released()) {
    const int step = frame->snapshot->record.step;
    post([this, step] { emit paused(step); });
    wake_.wait(lock, released);
    post([this] { emit resumed(); });
  }
  // A pending trim ends this run() call; work() applies it and runs on (Runner is not thread-safe).
  return request_.has_value() ? CallbackResult::kAbort : CallbackResult::kContinue;
}

void RunController::deliver() {
  if (auto frame = mailbox_.take()) emit frame_ready(*frame);
}

int RunController::frame_count() const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  return static_cast<int>(history_.size());
}

std::shared_ptr<const RunFrame> RunController::frame(int index) const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  if (index < 0 || index >= static_cast<int>(history_.size())) return nullptr;
  return history_[static_cast<std::size_t>(index)];
}

std::vector<coupling::StepRecord> RunController::records() const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  std::vector<coupling::StepRecord> out;
  out.reserve(history_.size());
  for (const auto& f : history_) out.push_back(f->snapshot->record);
  return out;
}

std::vector<TrimMark> RunController::trim_marks() const {
  std::lock_guard<std::mutex> lock(history_mutex_);
  return marks_;
}

}  // namespace telltale::app
