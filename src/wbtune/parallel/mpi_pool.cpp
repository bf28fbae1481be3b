// MpiWorld with Open MPI (mpi_pool.hpp). Messages are texts (MPI_CHAR), a line of each header
// field and then the payload's bytes as they are:
//   rank 0 -> rank r   kItem    "K\nNAME\n" + item description      (K: the item's index)
//   rank r -> rank 0   kResult  "K\n" + the result (result_text.hpp: "value\n..." or "error\n...";
//                               K is -1 with an error when the rank could not read the item)
//   rank 0 -> rank r   kStop    empty: no more items, finalise and leave
// Waiting is a probe-and-sleep loop, not a blocking call: Open MPI's blocking receive spins on
// a core, which would take it from the child computing an item on the same machine.
#include "wbtune/parallel/mpi_pool.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/parallel/result_text.hpp"

#include <mpi.h>
#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <string_view>
#include <utility>

namespace wbtune::parallel {

namespace {

constexpr int kItem = 1;
constexpr int kResult = 2;
constexpr int kStop = 3;

bool started = false;  // MPI_Init may be called once per process

void check(int code, const std::string& what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING] = {};
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw Error("MPI: " + what + " failed (" + std::string(text, static_cast<std::size_t>(length)) + ")");
}

void pause_briefly() {
  const timespec delay{0, 1'000'000};  // 1 ms
  nanosleep(&delay, nullptr);
}

void send_text(int destination, int tag, const std::string& text) {
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, destination, tag, MPI_COMM_WORLD),
        "sending to rank " + std::to_string(destination));
}

// The message `status` announced (after a probe).
std::string receive_text(const MPI_Status& status) {
  int length = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &length), "reading a message's length");
  std::string text(static_cast<std::size_t>(length), '\0');
  check(MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "receiving from rank " + std::to_string(status.MPI_SOURCE));
  return text;
}

// A message from `source` with `tag` if one is waiting.
std::optional<MPI_Status> probe(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status), "probing for messages");
  return flag ? std::optional<MPI_Status>(status) : std::nullopt;
}

// The header line of `text` that starts at `from`, `from` moved past its newline; nullopt when there is no newline.
std::optional<std::string_view> next_line(std::string_view text, std::size_t& from) {
  const std::size_t end = text.find('\n', from);
  if (end == std::string_view::npos) return std::nullopt;
  const std::string_view line = text.substr(from, end - from);
  from = end + 1;
  return line;
}

// An item index line: a whole number and nothing else.
std::optional<int> index_in(std::optional<std::string_view> line) {
  int index = -1;
  if (!line || line->empty()) return std::nullopt;
  const auto [end, error] = std::from_chars(line->data(), line->data() + line->size(), index);
  if (error != std::errc() || end != line->data() + line->size()) return std::nullopt;
  return index;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown host";
  return name;
}

}  // namespace

MpiWorld::MpiWorld() {
  if (started) throw Error("MPI can be started only once per process");
  started = true;
  // The forked children never call MPI; Open MPI's fork warning (for InfiniBand) does not apply.
  setenv("OMPI_MCA_mpi_warn_on_fork", "0", 0);
  int initialised = 0;
  check(MPI_Initialized(&initialised), "MPI_Initialized");
  if (!initialised) check(MPI_Init(nullptr, nullptr), "MPI_Init");
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);  // errors become wbtune::Error
  host_ = host_name();
  busy_.assign(static_cast<std::size_t>(size_), -1);
  try {
    scratch_ = std::make_unique<io::ScratchFolder>("wbtune-mpi-rank" + std::to_string(rank_) + "-" + std::to_string(getpid()) + "-");
  } catch (const Error& e) {
    MPI_Abort(MPI_COMM_WORLD, 2);  // a rank without its folder cannot take part: end the job
    throw Error(std::string(e.what()) + " (the scratch folder of MPI rank " + std::to_string(rank_) + ")");
  }
}

MpiWorld::~MpiWorld() {
  if (rank_ == 0) stop_workers();
  scratch_.reset();  // the folder goes before MPI does
  MPI_Finalize();
}

void MpiWorld::stop_workers() noexcept {
  if (stopped_) return;
  stopped_ = true;
  try {
    for (int r = 1; r < size_; ++r) send_text(r, kStop, "");
    // A rank still at an item (after an error on rank 0) sends its result; take it so that
    // rank is not left waiting in MPI_Send while everyone else finalises.
    for (int r = 1; r < size_; ++r)
      while (busy_[static_cast<std::size_t>(r)] >= 0) {
        if (const auto status = probe(r, kResult)) {
          (void)receive_text(*status);
          busy_[static_cast<std::size_t>(r)] = -1;
        } else {
          pause_briefly();
        }
      }
  } catch (...) {
    MPI_Abort(MPI_COMM_WORLD, 3);  // cannot end the job in order: end it at once
  }
}

namespace {

// A result message from any rank: (item index, result); the rank is marked free in `busy`.
std::optional<std::pair<int, JobResult>> take_result(std::vector<int>& busy) {
  const auto status = probe(MPI_ANY_SOURCE, kResult);
  if (!status) return std::nullopt;
  const std::string text = receive_text(*status);
  int& item = busy[static_cast<std::size_t>(status->MPI_SOURCE)];
  const int expected = item;
  item = -1;
  const auto unreadable = [&](const std::string& why) {
    const std::string rank = std::to_string(status->MPI_SOURCE);
    return std::make_pair(expected, JobResult{"", "MPI rank " + rank + " sent an unreadable result (" + why + ")"});
  };
  std::size_t from = 0;
  const std::optional<int> index = index_in(next_line(text, from));
  if (!index) return unreadable("no item index on its first line");
  std::optional<JobResult> result = result_from_text(std::string_view(text).substr(from));
  if (!result) return unreadable("it holds neither a value nor an error");
  // -1: the rank could not read the item message; its error says why.
  if (*index != expected && !(*index == -1 && !result->ok()))
    return unreadable("result for item " + std::to_string(*index) + ", expected item " + std::to_string(expected));
  return std::make_pair(expected, std::move(*result));
}

// An item message's index, phase name and description; an Error when it has no such header.
struct ItemMessage {
  int index = -1;
  std::string name, item;
};

ItemMessage read_item(const std::string& text) {
  std::size_t from = 0;
  ItemMessage message;
  const std::optional<int> index = index_in(next_line(text, from));
  const std::optional<std::string_view> name = next_line(text, from);
  if (!index || !name) throw Error("an item message from rank 0 without its index and name lines");
  message.index = *index;
  message.name = std::string(*name);
  message.item = text.substr(from);
  return message;
}

}  // namespace

void MpiWorld::run_items(const std::string& name, const std::vector<std::string>& items, const ItemJob& job,
                         const JobDone& on_done) {
  if (rank_ != 0) throw Error("MpiWorld::run_items is for rank 0; rank " + std::to_string(rank_) + " serves items");
  if (name.find('\n') != std::string::npos) throw Error("MpiWorld::run_items: the phase name '" + name + "' holds a newline");
  const int count = static_cast<int>(items.size());
  const JobDone ordered = in_item_order(on_done);
  const Job local_job = [&](int k) { return job(items[static_cast<std::size_t>(k)]); };
  std::optional<ChildJob> local;  // rank 0's own item, in a child of its own
  int next = 0;
  int done = 0;
  try {
    while (done < count) {
      bool progressed = false;
      for (int r = 1; r < size_ && next < count; ++r) {
        if (busy_[static_cast<std::size_t>(r)] >= 0) continue;
        send_text(r, kItem, std::to_string(next) + "\n" + name + "\n" + items[static_cast<std::size_t>(next)]);
        busy_[static_cast<std::size_t>(r)] = next++;
        progressed = true;
      }
      if (!local && next < count) {
        local = start_child(local_job, next++, scratch_->path(), name);
        progressed = true;
      }
      if (auto received = take_result(busy_)) {
        ++done;
        ordered(received->first, received->second);
        progressed = true;
      }
      if (local)
        if (auto result = poll_child(*local)) {
          const int index = local->index;
          local.reset();
          ++done;
          ordered(index, *result);
          progressed = true;
        }
      if (!progressed) pause_briefly();
    }
  } catch (...) {
    if (local) stop_child(*local);
    throw;
  }
}

void MpiWorld::serve(const ItemJob& job) {
  if (rank_ == 0) throw Error("MpiWorld::serve is for ranks > 0; rank 0 hands out the items");
  for (;;) {
    std::optional<MPI_Status> status;
    while (!(status = probe(0, MPI_ANY_TAG))) pause_briefly();
    const std::string text = receive_text(*status);
    if (status->MPI_TAG == kStop) return;
    int index = -1;
    JobResult result;
    try {
      const ItemMessage message = read_item(text);
      index = message.index;
      const ChildJob child = start_child([&](int) { return job(message.item); }, index, scratch_->path(), message.name);
      result = wait_child(child);
    } catch (const std::exception& e) {
      result = {"", *e.what() ? e.what() : "unknown exception"};
    }
    if (!result.ok()) result.error = "MPI rank " + std::to_string(rank_) + " on " + host_ + ": " + result.error;
    send_text(0, kResult, std::to_string(index) + "\n" + result_text(result));
  }
}

}  // namespace wbtune::parallel
