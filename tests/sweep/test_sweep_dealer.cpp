// Which rank runs which case (sweep_dealer.hpp): every case exactly once, the documented static
// shares, guided chunks for the other ranks, and a pool that is safe to drain from many threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "superblock/host/sweep_dealer.hpp"

namespace sw = superblock::sweep;

namespace {

// Deals [first, total) to `ranks` ranks as superblock sweep does: every rank's share, then rank
// 0's pool alternately to a thread of rank 0 and to the other ranks in turn, until it is empty.
// Returns how many times each case was handed out (index: case).
std::vector<int> dealAll(std::size_t first, std::size_t total, int ranks) {
  std::vector<int> seen(total, 0);
  std::vector<std::unique_ptr<sw::CaseDealer>> dealers;
  for (int r = 0; r < ranks; ++r) dealers.push_back(std::make_unique<sw::CaseDealer>(first, total, r, ranks));
  for (const auto& d : dealers)
    for (std::size_t k : d->share()) ++seen.at(k);
  for (int turn = 0;; ++turn) {
    const sw::CaseRange r = turn % 2 == 0 ? dealers[0]->next() : dealers[0]->forRank();
    if (r.empty()) break;
    for (std::size_t k = r.begin; k < r.end; ++k) ++seen.at(k);
  }
  for (int r = 1; r < ranks; ++r) EXPECT_TRUE(dealers[r]->next().empty()) << "only rank 0 holds the pool";
  return seen;
}

}  // namespace

TEST(SweepDealer, EveryCaseIsDealtExactlyOnceWhateverTheRanksAndTheResumePoint) {
  for (std::size_t total : {0u, 1u, 2u, 3u, 12u, 200u, 201u})
    for (std::size_t first : {std::size_t{0}, total / 3, total})
      for (int ranks : {1, 2, 3, 7}) {
        const std::vector<int> seen = dealAll(first, total, ranks);
        for (std::size_t k = 0; k < total; ++k)
          ASSERT_EQ(seen[k], k < first ? 0 : 1)
              << "case " << k << " of [" << first << ", " << total << ") on " << ranks << " ranks";
      }
}

TEST(SweepDealer, TheFirstHalfIsInterleavedAndTheChunksShrinkAsThePoolEmpties) {
  // 200 cases on 2 ranks: rank r runs r, r + 2, ..., 98 + r; rank 0 keeps [100, 200).
  const sw::CaseDealer rank1(0, 200, 1, 2);
  ASSERT_EQ(rank1.share().size(), 50u);
  EXPECT_EQ(rank1.share().front(), 1u);
  EXPECT_EQ(rank1.share().back(), 99u);
  sw::CaseDealer rank0(0, 200, 0, 2);
  ASSERT_EQ(rank0.share().size(), 50u);
  EXPECT_EQ(rank0.share().back(), 98u);
  // ceil(left / (2 ranks)): 100 left -> 25; one for a thread of rank 0; 74 left -> 19.
  sw::CaseRange c = rank0.forRank();
  EXPECT_EQ(c.begin, 100u);
  EXPECT_EQ(c.end, 125u);
  c = rank0.next();
  EXPECT_EQ(c.begin, 125u);
  EXPECT_EQ(c.size(), 1u);
  EXPECT_EQ(rank0.forRank().size(), 19u);
  std::size_t last = 19;
  for (c = rank0.forRank(); !c.empty(); c = rank0.forRank()) {
    EXPECT_LE(c.size(), last);
    last = c.size();
  }
  EXPECT_EQ(last, 1u) << "the pool ends in single cases";
}

TEST(SweepDealer, OneRankKeepsEveryCaseInItsShare) {
  sw::CaseDealer alone(5, 12, 0, 1);
  ASSERT_EQ(alone.share().size(), 7u);
  EXPECT_EQ(alone.share().front(), 5u);
  EXPECT_EQ(alone.share().back(), 11u);
  EXPECT_TRUE(alone.next().empty());
  EXPECT_TRUE(alone.forRank().empty());
}

TEST(SweepDealer, ThreadsDrainingThePoolTogetherGetEachCaseOnce) {
  constexpr std::size_t kTotal = 20000;
  sw::CaseDealer rank0(0, kTotal, 0, 2);
  std::vector<std::atomic<int>> seen(kTotal);
  std::vector<std::jthread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (;;) {
        const sw::CaseRange r = t == 0 ? rank0.forRank() : rank0.next();
        if (r.empty()) return;
        for (std::size_t k = r.begin; k < r.end; ++k) ++seen[k];
      }
    });
  threads.clear();
  for (std::size_t k = kTotal / 2; k < kTotal; ++k) ASSERT_EQ(seen[k].load(), 1) << "case " << k;
}
