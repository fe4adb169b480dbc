#include "sweep_queues.hpp"

#include <utility>

namespace superblock::cli {

Worklist::Worklist(sweep::CaseDealer& dealer, std::size_t low_water, std::function<void()> on_low)
    : dealer_(dealer), low_water_(low_water), on_low_(std::move(on_low)) {}

std::size_t Worklist::leftLocked() const {
  std::size_t left = dealer_.share().size() - shared_next_;
  for (const sweep::CaseRange& c : chunks_) left += c.size();
  return left;
}

bool Worklist::takeLocked(std::size_t& k) {
  if (shared_next_ < dealer_.share().size()) {
    k = dealer_.share()[shared_next_++];
    return true;
  }
  if (chunks_.empty()) return false;
  k = chunks_.front().begin++;
  if (chunks_.front().empty()) chunks_.pop_front();
  return true;
}

bool Worklist::next(std::size_t& k) {
  std::unique_lock lock(mutex_);
  if (dealer_.holdsPool()) {  // rank 0: its share, then the pool; it never waits for chunks
    if (takeLocked(k)) return true;
    lock.unlock();
    const sweep::CaseRange r = dealer_.next();
    k = r.begin;
    return !r.empty();
  }
  bool got = takeLocked(k);
  if (!got) {
    if (!closed_) {
      lock.unlock();
      on_low_();
      lock.lock();
    }
    cv_.wait(lock, [&] { return closed_ || !chunks_.empty(); });
    got = takeLocked(k);
  }
  const bool low = !closed_ && leftLocked() < low_water_;
  lock.unlock();
  if (low) on_low_();
  return got;
}

void Worklist::add(sweep::CaseRange cases) {
  {
    std::lock_guard lock(mutex_);
    if (!cases.empty()) chunks_.push_back(cases);
  }
  cv_.notify_all();
}

void Worklist::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  cv_.notify_all();
}

bool Worklist::low() const {
  std::lock_guard lock(mutex_);
  return !dealer_.holdsPool() && !closed_ && leftLocked() < low_water_;
}

void Outbox::push(sweep::CaseOutcome o) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(o));
  }
  cv_.notify_one();
}

void Outbox::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  cv_.notify_one();
}

void Outbox::wake() {
  {
    std::lock_guard lock(mutex_);
    woken_ = true;
  }
  cv_.notify_one();
}

Outbox::Got Outbox::pop(sweep::CaseOutcome& o, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, wait, [&] { return closed_ || woken_ || !queue_.empty(); });
  woken_ = false;
  if (queue_.empty()) return closed_ ? Got::Closed : Got::Nothing;
  o = std::move(queue_.front());
  queue_.pop_front();
  return Got::Outcome;
}

}  // namespace superblock::cli
