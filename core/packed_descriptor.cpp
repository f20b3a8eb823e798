#include "omnitopo/core/packed_descriptor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "omnitopo/core/contract.h"

namespace omnitopo {

namespace {

// Symbols, each a step from the previous code (the code before sector 0 is the top level, an empty sector):
// 0..10 step −5..+5; kRun: the previous code again 2..17 times (one more symbol: count − 2); kLongRun: 18..273
// times (two more: count − 18, high half first); kUp/kDown: a step of ±6..±21 (one more: |step| − 6);
// kCode: the code itself (two more, high half first).
constexpr int kSmallStep = 5;
constexpr std::uint8_t kRun = 11, kUp = 12, kDown = 13, kCode = 14, kLongRun = 15;
constexpr int kShortRuns = 16, kLongRuns = 256, kBigSteps = 16;

class NibbleWriter {
 public:
  void put(std::uint8_t symbol) {
    if (count_ % 2 == 0)
      bytes_.push_back(symbol);
    else
      bytes_.back() = static_cast<std::uint8_t>(bytes_.back() | (symbol << 4));
    ++count_;
  }
  /// The bytes in a vector of exactly their size (PackedDescriptor::bytes counts capacity).
  std::vector<std::uint8_t> take() { return {bytes_.begin(), bytes_.end()}; }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t count_ = 0;
};

class NibbleReader {
 public:
  explicit NibbleReader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
  std::uint8_t get() {
    OMNITOPO_EXPECTS("DESC-8", next_ / 2 < bytes_.size());
    const std::uint8_t b = bytes_[next_ / 2];
    const auto symbol = static_cast<std::uint8_t>(next_ % 2 == 0 ? b & 0x0F : b >> 4);
    ++next_;
    return symbol;
  }

 private:
  const std::vector<std::uint8_t>& bytes_;
  std::size_t next_ = 0;
};

}  // namespace

float packLevel(int code, float d_max) {
  OMNITOPO_EXPECTS("DESC-8", code >= 1 && code <= kPackLevels);
  if (code == kPackLevels) return d_max;
  return static_cast<float>(static_cast<double>(code) * static_cast<double>(d_max) / kPackLevels);
}

int packCode(float e, float d_max) {
  int c = static_cast<int>(std::floor(static_cast<double>(e) * kPackLevels / static_cast<double>(d_max)));
  c = std::clamp(c, 1, kPackLevels);
  while (c < kPackLevels && packLevel(c + 1, d_max) <= e) ++c;
  while (c > 1 && packLevel(c, d_max) > e) --c;
  return c;
}

std::vector<std::uint8_t> PackedDescriptor::encode(const Descriptor& D) {
  NibbleWriter out;
  auto putByte = [&](int v) {
    out.put(static_cast<std::uint8_t>(v >> 4));
    out.put(static_cast<std::uint8_t>(v & 0x0F));
  };
  int prev = kPackLevels;
  for (int j = 0; j < D.size();) {
    const int c = packCode(D[j], D.dMax());
    int run = 0;
    while (j + run < D.size() && run < 2 + kShortRuns + kLongRuns - 1 && packCode(D[j + run], D.dMax()) == prev) ++run;
    if (run >= 2 + kShortRuns) {
      out.put(kLongRun);
      putByte(run - 2 - kShortRuns);
    } else if (run >= 2) {
      out.put(kRun);
      out.put(static_cast<std::uint8_t>(run - 2));
    } else {
      const int step = c - prev;
      const int size = std::abs(step);
      if (size <= kSmallStep) {
        out.put(static_cast<std::uint8_t>(step + kSmallStep));
      } else if (size <= kSmallStep + kBigSteps) {
        out.put(step > 0 ? kUp : kDown);
        out.put(static_cast<std::uint8_t>(size - kSmallStep - 1));
      } else {
        out.put(kCode);
        putByte(c);
      }
      run = 1;
      prev = c;
    }
    j += run;
  }
  return out.take();
}

PackedDescriptor PackedDescriptor::pack(const Descriptor& D) {
  PackedDescriptor P;
  P.size_ = static_cast<std::uint32_t>(D.size());
  P.d_max_ = D.dMax();
  P.nibbles_ = encode(D);
#ifdef OMNITOPO_CHECKED
  const Descriptor Q = P.unpack();
  for (int j = 0; j < D.size(); ++j) OMNITOPO_ENSURES("DESC-8", Q[j] == packLevel(packCode(D[j], D.dMax()), D.dMax()));
  OMNITOPO_ENSURES("DESC-8", encode(Q) == P.nibbles_);
#endif
  return P;
}

Descriptor PackedDescriptor::unpack() const {
  if (size_ == 0) return {};
  std::vector<float> ranges;
  ranges.reserve(size_);
  NibbleReader in(nibbles_);
  auto getByte = [&] {
    const int high = in.get();
    return (high << 4) | in.get();
  };
  int code = kPackLevels;
  while (ranges.size() < size_) {
    const std::uint8_t s = in.get();
    int times = 1;
    if (s == kRun)
      times = 2 + in.get();
    else if (s == kLongRun)
      times = 2 + kShortRuns + getByte();
    else if (s == kUp)
      code += kSmallStep + 1 + in.get();
    else if (s == kDown)
      code -= kSmallStep + 1 + in.get();
    else if (s == kCode)
      code = getByte();
    else
      code += s - kSmallStep;
    OMNITOPO_EXPECTS("DESC-8", code >= 1 && code <= kPackLevels && ranges.size() + times <= size_);
    ranges.insert(ranges.end(), static_cast<std::size_t>(times), packLevel(code, d_max_));
  }
  Result<Descriptor> D = Descriptor::fromRanges(std::move(ranges), d_max_);
  OMNITOPO_ENSURES("DESC-8", D.ok());
  return std::move(D).value();
}

}  // namespace omnitopo
