#pragma once
// The subcommands of `vsss`. Each lives in its own cmd_<name>.cpp; main.cpp dispatches on the
// first word. argv[0] of a subcommand is its own name.

namespace vsss::app {

int runSim(int argc, char** argv);
int runBt(int argc, char** argv);
int runMatch(int argc, char** argv);
int runScenarioCommand(int argc, char** argv);
int runReplay(int argc, char** argv);
int runRender(int argc, char** argv);
int runTournament(int argc, char** argv);
int runMerge(int argc, char** argv);
int runServe(int argc, char** argv);
int runPlay(int argc, char** argv);
int runReferee(int argc, char** argv);
int runCalibrate(int argc, char** argv);
int runStats(int argc, char** argv);
int runFairness(int argc, char** argv);

}  // namespace vsss::app
