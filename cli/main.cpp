#include <exception>
#include <iostream>

#include "commands.hpp"
#include "signal_cleanup.hpp"
#include "palpate/experiment/mpi_world.hpp"
#include "palpate/core/input_error.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 1;

}  // namespace

int palpate::cli::print_failure(const std::exception& e) {
  if (dynamic_cast<const palpate::core::InputError*>(&e) != nullptr) {
    std::cerr << "palpate: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cerr << "palpate: internal error: " << e.what() << "\n";
  return kExitInternal;
}

int main(int argc, char** argv) {
  palpate::cli::remove_temporaries_on_signals();
  if (!palpate::cli::die_with_parent_when_asked()) return kExitInternal;
  CLI::App app{"palpate: tactile exploration of unknown objects, reconstruction and evaluation"};
  app.set_version_flag("--version", PALPATE_VERSION);
  app.require_subcommand(1);
  palpate::cli::add_explore_command(app);
  palpate::cli::add_evaluate_command(app);
  palpate::cli::add_bump_command(app);
  palpate::cli::add_objects_command(app);
  palpate::cli::add_reconstruct_command(app);
  palpate::cli::add_report_command(app);
  palpate::cli::add_sweep_command(app);
  palpate::cli::add_demo_command(app);
  palpate::cli::add_view_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "palpate: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const palpate::experiment::ReportedByAnotherProcess& e) {
    return e.exit_code;
  } catch (const std::exception& e) {
    return palpate::cli::print_failure(e);
  }
  return 0;
}
