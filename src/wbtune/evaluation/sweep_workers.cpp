#include "wbtune/evaluation/sweep_workers.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/evaluation/work_items.hpp"
#include "wbtune/parallel/process_pool.hpp"

#include <cstdlib>
#include <optional>
#include <ostream>

namespace wbtune::evaluation {

std::unique_ptr<parallel::MpiWorld> start_mpi(const SampleEfficiencyOptions& options) {
  return parallel::join_mpi_job("the whole sweep",
                                "this machine's process pool (--jobs " + std::to_string(options.jobs) + ")", options.progress);
}

void serve_and_exit(std::unique_ptr<parallel::MpiWorld> world, const SampleEfficiencyOptions& options) {
  std::optional<Sweep> sweep;
  std::string setup_error;
  try {
    sweep = prepare_sweep(options);
  } catch (const std::exception& e) {
    setup_error = std::string("cannot set up the sweep: ") + e.what();  // every item this rank gets fails with this
  }
  world->serve([&](const std::string& item) {
    if (!sweep) throw Error(setup_error);
    return compute_item(*sweep, options, item);
  });
  world.reset();  // MPI_Finalize
  std::exit(0);
}

Spread make_spread(parallel::MpiWorld* world, const Sweep& sweep, const SampleEfficiencyOptions& options,
                   const std::filesystem::path& scratch) {
  if (world) {
    if (options.progress)
      *options.progress << "MPI: " << world->size() << " ranks; each runs one item at a time"
                        << (options.jobs > 1 ? " (--jobs applies to a sweep without MPI)" : "") << std::endl;
    return [world, &sweep, &options](const std::string& name, const std::vector<std::string>& items, const parallel::JobDone& on_done) {
      world->run_items(name, items, [&](const std::string& item) { return compute_item(sweep, options, item); }, on_done);
    };
  }
  return [&sweep, &options, scratch](const std::string& name, const std::vector<std::string>& items, const parallel::JobDone& on_done) {
    parallel::run_in_processes(
        static_cast<int>(items.size()), options.jobs, scratch, name,
        [&](int k) { return compute_item(sweep, options, items[static_cast<std::size_t>(k)]); }, parallel::in_item_order(on_done));
  };
}

}  // namespace wbtune::evaluation
