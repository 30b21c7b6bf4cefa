// narrowgap: plans how a manikin's hand gets into a narrow gap of an assembly.
// Parses the command line, runs one subcommand and maps its outcome to the
// exit status: 0 plan found, 3 no plan, 4 cut by a time limit (no verdict),
// 2 bad input (and output errors), 1 internal error, 130/143 stopped by
// SIGINT/SIGTERM.
#include <unistd.h>

#include <exception>
#include <iostream>

#include "commands.h"
#include "narrowgap/error.h"
#include "narrowgap/interrupt.h"

int main(int argc, char** argv) {
  using namespace narrowgap::cli;
  // Once main() returns the process ends by itself: the interrupt watchdog stands down.
  struct Disarm {
    ~Disarm() { narrowgap::disarmInterruptWatchdog(); }
  } disarm;
  CLI::App app{"narrowgap: plan a virtual manikin's hand into a narrow gap of a product assembly", "narrowgap"};
  app.set_version_flag("--version", std::string("narrowgap ") + NARROWGAP_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 plan found, 3 ran but no plan, 4 a time limit cut the run short (no verdict), 2 bad input\n"
      "or an output folder refused or not writable, 1 internal error, 130 and 143 stopped by Ctrl-C (SIGINT) and\n"
      "SIGTERM.\n"
      "Run `narrowgap <command> --help` for a command's options.");
  const Subcommand commands[] = {addRunCommand(app), addValidateCommand(app), addPluginsCommand(app),
                                 addCompareCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or the error
    return code == 0 ? kExitPlanFound : kExitBadInput;
  }
  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    std::cerr << "error: no command given; run `narrowgap --help`\n";
    return kExitBadInput;
  } catch (const narrowgap::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const narrowgap::Interrupted& e) {
    // On a terminal the progress bar's line (and the ^C) is still open.
    std::cerr << (isatty(STDERR_FILENO) ? "\n" : "") << "narrowgap: " << e.what() << "\n";
    return narrowgap::interruptExitStatus(e.signalNumber());
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternalError;
  } catch (...) {
    std::cerr << "internal error: unknown exception\n";
    return kExitInternalError;
  }
}
