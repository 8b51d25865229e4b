#pragma once
// Box2D's built-in step profiler (b2World::GetProfile) is off in every binary that links
// vsss_sim: see sim/src/box2d_profiler.cpp for how and why. Benchmarks and tests may switch it
// back on to measure what it costs or to show that games do not depend on it. Switch it only
// between steps: a step timed half on, half off reports nonsense (games are unaffected).
namespace vsss::sim {

void setBox2dProfiler(bool on);
bool box2dProfilerOn();

}  // namespace vsss::sim
