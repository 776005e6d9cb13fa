// ROS-free monotone priority queue (radix heap) for A* with a consistent heuristic: popped keys never
// decrease, so items live in 33 buckets by the highest bit in which their key differs from the last popped
// key. Keys are the bit patterns of non-negative floats (which order like the floats).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace swipebot_planner
{
class RadixHeap
{
public:
  struct Item
  {
    uint32_t key;
    int idx;
  };

  static uint32_t keyOf(float f)
  {
    uint32_t k;
    std::memcpy(&k, &f, sizeof(k));
    return k;
  }

  void clear()
  {
    for (auto& b : buckets_)
    {
      b.clear();
    }
    last_ = 0;
    size_ = 0;
  }
  bool empty() const
  {
    return size_ == 0;
  }
  size_t size() const
  {
    return size_;
  }
  /** Keys below the last popped key (float rounding of f) are raised to it: popped next, in LIFO order. */
  void push(uint32_t key, int idx)
  {
    if (key < last_)
    {
      key = last_;
    }
    buckets_[bucketOf(key)].push_back(Item{ key, idx });
    ++size_;
  }
  /** Smallest key; among equal keys the most recently pushed. Precondition: !empty(). */
  Item pop()
  {
    if (buckets_[0].empty())
    {
      size_t i = 1;
      while (buckets_[i].empty())
      {
        ++i;
      }
      uint32_t smallest = buckets_[i][0].key;
      for (const Item& it : buckets_[i])
      {
        smallest = it.key < smallest ? it.key : smallest;
      }
      last_ = smallest;
      for (const Item& it : buckets_[i])
      {
        buckets_[bucketOf(it.key)].push_back(it);
      }
      buckets_[i].clear();
    }
    const Item it = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return it;
  }
  /** All queued items (any order), e.g. to re-key them. */
  std::vector<Item> drain()
  {
    std::vector<Item> all;
    all.reserve(size_);
    for (auto& b : buckets_)
    {
      all.insert(all.end(), b.begin(), b.end());
    }
    clear();
    return all;
  }

private:
  size_t bucketOf(uint32_t key) const
  {
    return key == last_ ? 0 : 32 - static_cast<size_t>(__builtin_clz(key ^ last_));
  }

  std::array<std::vector<Item>, 33> buckets_;
  uint32_t last_ = 0;
  size_t size_ = 0;
};

}  // namespace swipebot_planner
