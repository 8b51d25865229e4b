// Switches off Box2D's step profiler without patching Box2D.
//
// Box2D 2.4.1 times every b2World::Step, its islands and its TOI solver with b2Timer, and
// Debian's libbox2d.so (no b2_timer compile switch) reads gettimeofday for every timer: about
// 30 % of a game on a VM's kvm-clock. The timings only fill b2World::GetProfile(), which nothing
// of ours reads, so games do not depend on them.
//
// libbox2d.so exports b2Timer's constructor, Reset and GetMilliseconds with default visibility
// and calls them through its PLT (objdump -R: R_X86_64_JUMP_SLOT), so the dynamic linker binds
// those calls to the first definition in the lookup order, which is the executable's own: ELF
// symbol interposition, the same mechanism malloc replacements use. Defining the three members
// here (the class's own declaration, no copy of Box2D) makes every timer a no-op reading no
// clock. vsss_sim links this file as a whole archive (sim/CMakeLists.txt), so every executable
// that links vsss_sim carries and exports the definitions even though no code of ours calls
// them; a plain archive member nobody references would be dropped by the linker. To check a
// binary: `LD_DEBUG=bindings build/release/bench/bench_sim 1 1 2>&1 | grep b2Timer` shows
// libbox2d.so's references bound to the executable (`nm -D --defined-only` lists the three).
// Strictly, two definitions of one member break C++'s one-definition rule; the ELF platform
// defines the outcome (the executable's wins everywhere), and it changes the shared library's
// behaviour without rebuilding, patching or preloading anything.
//
// setBox2dProfiler(true) forwards to Box2D's own definitions again (found with
// dlsym(RTLD_NEXT)) so that bench_sim and the tests can compare both ways in one binary.
#include "vsss/sim/box2d_profiler.h"

#include <box2d/b2_timer.h>
#include <dlfcn.h>

#include <atomic>
#include <stdexcept>

namespace {

// Box2D's own members as free functions taking `this` (Itanium C++ ABI).
using ResetFn = void (*)(b2Timer*);
using MillisecondsFn = float (*)(const b2Timer*);

std::atomic<bool> profiler_on{false};
std::atomic<ResetFn> box2d_reset{nullptr};
std::atomic<MillisecondsFn> box2d_milliseconds{nullptr};

}  // namespace

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {
  if (profiler_on.load(std::memory_order_acquire)) {
    box2d_reset.load(std::memory_order_relaxed)(this);
  }
}

void b2Timer::Reset() {
  if (profiler_on.load(std::memory_order_acquire)) {
    box2d_reset.load(std::memory_order_relaxed)(this);
  }
}

float b2Timer::GetMilliseconds() const {
  if (profiler_on.load(std::memory_order_acquire)) {
    return box2d_milliseconds.load(std::memory_order_relaxed)(this);
  }
  return 0.0f;
}

namespace vsss::sim {

void setBox2dProfiler(bool on) {
  if (on && !box2d_reset.load()) {
    // The next definitions after this executable's: libbox2d.so's.
    const auto reset = reinterpret_cast<ResetFn>(dlsym(RTLD_NEXT, "_ZN7b2Timer5ResetEv"));
    const auto ms =
        reinterpret_cast<MillisecondsFn>(dlsym(RTLD_NEXT, "_ZNK7b2Timer15GetMillisecondsEv"));
    if (!reset || !ms) throw std::runtime_error("Box2D's b2Timer is not in a shared library");
    box2d_reset.store(reset);
    box2d_milliseconds.store(ms);
  }
  profiler_on.store(on, std::memory_order_release);
}

bool box2dProfilerOn() {
  return profiler_on.load(std::memory_order_acquire);
}

}  // namespace vsss::sim
