// A small MPI program for test_mpi: `mpirun -np K mpi_pool_probe N CRASH` spreads items
// 0..N-1 (their text: the decimal number) over the ranks with MpiWorld; item CRASH kills its
// own process (SIGKILL, as a crashing simulation would). Rank 0 prints one JSON line per
// result, {"index": K, "result": {"n", "square", "rank"} or {"error": TEXT}}, in the order
// on_done gets them.
#include "wbtune/parallel/mpi_pool.hpp"

#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: mpi_pool_probe ITEMS CRASH_ITEM\n";
    return 2;
  }
  const int count = std::atoi(argv[1]);
  const int crash = std::atoi(argv[2]);
  try {
    wbtune::parallel::MpiWorld world;
    const int rank = world.rank();
    const wbtune::parallel::ItemJob job = [rank, crash](const std::string& item) {
      const int n = std::stoi(item);
      if (n == crash) kill(getpid(), SIGKILL);
      const timespec delay{0, 100'000'000L * (3 - n % 3)};
      nanosleep(&delay, nullptr);
      return nlohmann::json{{"n", n}, {"square", n * n}, {"rank", rank}}.dump();
    };
    if (rank != 0) {
      world.serve(job);
      return 0;
    }
    std::vector<std::string> items;
    for (int n = 0; n < count; ++n) items.push_back(std::to_string(n));
    world.run_items("probe", items, job, [](int index, const wbtune::parallel::JobResult& result) {
      const nlohmann::json shown = result.ok() ? nlohmann::json::parse(result.value) : nlohmann::json{{"error", result.error}};
      std::cout << nlohmann::json{{"index", index}, {"result", shown}}.dump() << std::endl;
    });
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "mpi_pool_probe: " << e.what() << "\n";
    return 1;
  }
}
