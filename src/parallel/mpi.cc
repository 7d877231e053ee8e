#include "gaitlab/parallel/mpi.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "gaitlab/util/interrupt.h"

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <sanitizer/lsan_interface.h>

#include <fstream>
#endif

namespace gaitlab::parallel {
namespace {

// In the sanitized build, OpenMPI's allocations kept until exit by design are not reported as
// leaks. Two measures are needed:
// - What its main-thread start and finish allocate (its parameter registry, its components'
//   state) is not checked. Everything allocated outside those two calls is.
// - Before MPI_Finalize unloads its components, every shared object is pinned (RTLD_NODELETE),
//   so that LeakSanitizer can name the library of what OpenMPI's own threads allocated;
//   cmake/lsan.supp suppresses that library (PMIx). Unloaded, those frames show as
//   "<unknown module>", which no suppression can match.
#if defined(__SANITIZE_ADDRESS__)
using OpenMpiAllocationsNotChecked = __lsan::ScopedDisabler;

void pin_shared_objects() {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto path = line.find('/');
    if (path == std::string::npos || line.find(".so", path) == std::string::npos) continue;
    dlopen(line.c_str() + path, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
  }
}
#else
struct OpenMpiAllocationsNotChecked {};
void pin_shared_objects() {}
#endif

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// The counts and displacements of every rank's block of n; throws std::logic_error naming `who`
// when this rank passes `mine` values instead of its block's count.
void blocks(std::size_t n, std::size_t mine, const char* who, std::vector<int>& counts,
            std::vector<int>& displs) {
  const int size = mpi_size();
  counts.assign(size, 0);
  displs.assign(size, 0);
  for (int r = 0; r < size; ++r) {
    const Block b = block_of(n, r, size);
    counts[r] = static_cast<int>(b.size());
    displs[r] = static_cast<int>(b.begin);
  }
  if (static_cast<int>(mine) != counts[mpi_rank()]) {
    throw std::logic_error(std::string(who) + ": this rank's block has the wrong size");
  }
}

template <class T>
std::vector<T> all_gather_blocks(std::span<const T> mine, std::size_t n, MPI_Datatype type) {
  const int size = mpi_size();
  if (size == 1) return {mine.begin(), mine.end()};
  std::vector<int> counts, displs;
  blocks(n, mine.size(), "all_gather", counts, displs);
  std::vector<T> all(n);
  check(MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), type, all.data(), counts.data(),
                       displs.data(), type, MPI_COMM_WORLD),
        "MPI_Allgatherv");
  return all;
}

}  // namespace

bool MpiSession::launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

MpiSession::MpiSession(int* argc, char*** argv) {
  if (!launched_by_mpirun() || mpi_active()) return;
  int provided = 0;
  [[maybe_unused]] const OpenMpiAllocationsNotChecked not_checked;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised_ = true;
}

MpiSession::~MpiSession() {
  if (initialised_ && mpi_active()) {
    pin_shared_objects();
    [[maybe_unused]] const OpenMpiAllocationsNotChecked not_checked;
    MPI_Finalize();
  }
}

bool mpi_active() {
  int initialised = 0;
  int finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

int mpi_rank() {
  if (!mpi_active()) return 0;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int mpi_size() {
  if (!mpi_active()) return 1;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

void mpi_abort(int code) {
  if (mpi_active()) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

std::vector<double> gather_blocks(std::span<const double> mine, std::size_t n) {
  const int size = mpi_size();
  if (size == 1) return {mine.begin(), mine.end()};
  const int rank = mpi_rank();
  std::vector<int> counts, displs;
  blocks(n, mine.size(), "gather_blocks", counts, displs);
  std::vector<double> all(rank == 0 ? n : 0);
  check(MPI_Gatherv(mine.data(), counts[rank], MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                    MPI_DOUBLE, 0, MPI_COMM_WORLD),
        "MPI_Gatherv");
  return all;
}

double broadcast(double value) {
  if (mpi_size() == 1) return value;
  check(MPI_Bcast(&value, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return value;
}

std::string broadcast(const std::string& text) {
  if (mpi_size() == 1) return text;
  std::uint64_t length = text.size();
  check(MPI_Bcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string out = mpi_rank() == 0 ? text : std::string(length, '\0');
  check(MPI_Bcast(out.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return out;
}

std::vector<double> broadcast(std::vector<double> values) {
  if (mpi_size() == 1) return values;
  std::uint64_t length = values.size();
  check(MPI_Bcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  values.resize(length);
  check(MPI_Bcast(values.data(), static_cast<int>(length), MPI_DOUBLE, 0, MPI_COMM_WORLD),
        "MPI_Bcast");
  return values;
}

std::vector<int> MpiWorld::all_gather(std::span<const int> mine, std::size_t n) const {
  return all_gather_blocks(mine, n, MPI_INT);
}

std::vector<double> MpiWorld::all_gather(std::span<const double> mine, std::size_t n) const {
  return all_gather_blocks(mine, n, MPI_DOUBLE);
}

std::vector<std::string> MpiWorld::all_gather_text(const std::string& mine) const {
  const int size = mpi_size();
  if (size == 1) return {mine};
  const auto length = static_cast<std::uint64_t>(mine.size());
  std::vector<std::uint64_t> lengths(size);
  check(MPI_Allgather(&length, 1, MPI_UINT64_T, lengths.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD),
        "MPI_Allgather");
  std::vector<int> counts(size), displs(size);
  std::uint64_t total = 0;
  for (int r = 0; r < size; ++r) {
    if (total + lengths[r] > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      throw std::runtime_error("all_gather_text: more than 2 GB of text");
    }
    displs[r] = static_cast<int>(total);
    counts[r] = static_cast<int>(lengths[r]);
    total += lengths[r];
  }
  std::string all(total, '\0');
  check(MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_CHAR, all.data(),
                       counts.data(), displs.data(), MPI_CHAR, MPI_COMM_WORLD),
        "MPI_Allgatherv");
  std::vector<std::string> out(size);
  for (int r = 0; r < size; ++r) out[r] = all.substr(displs[r], counts[r]);
  return out;
}

namespace {

constexpr int kClaimTag = 30001;  // a rank asking rank 0 for an item (one byte)
constexpr int kItemTag = 30002;   // rank 0's answer: the item, or n when none is left
// How long a main thread sleeps between polls of its pending message. Each wake-up preempts a
// worker on a busy core, so the sleep doubles from kFirstPoll after each poll that finds nothing,
// up to kLongestPoll (items take seconds: a claim then waits at most 1% of one), and starts
// again at kFirstPoll after each message.
constexpr auto kFirstPoll = std::chrono::microseconds(50);
constexpr auto kLongestPoll = std::chrono::microseconds(10000);

// The sleep of a main thread's polls, backing off while nothing arrives.
class PollInterval {
 public:
  std::chrono::microseconds next() {
    const auto now = interval_;
    interval_ = std::min(2 * interval_, kLongestPoll);
    return now;
  }
  void arrived() { interval_ = kFirstPoll; }

 private:
  std::chrono::microseconds interval_ = kFirstPoll;
};

// What the worker threads and the main thread of one rank share in share_items, under `mutex`.
struct SharedItems {
  std::size_t n = 0;
  std::mutex mutex;
  std::condition_variable item_ready;  // an answer is queued, or the hand-out has closed
  std::condition_variable main_wake;   // a worker waits for an item, or has finished
  std::deque<std::size_t> answers;     // ranks > 0: items rank 0 gave, not yet taken
  std::size_t next = 0;                // rank 0: the next item to hand out
  bool closed = false;                 // no more items for this rank's workers
  int waiting = 0;                     // ranks > 0: workers waiting for an item
  int running = 0;                     // workers not yet finished
  std::exception_ptr error;            // the first failure (a body's exception, an interrupt)
  std::vector<std::size_t> ran;

  // Closes the hand-out with `e` as the failure, unless there is one already (lock held).
  void fail(std::exception_ptr e) {
    if (!error) error = std::move(e);
    closed = true;
    item_ready.notify_all();
  }
  void check_interrupt() {
    if (!closed && util::interrupt_requested()) {
      fail(std::make_exception_ptr(util::Interrupted("interrupted")));
    }
  }
  // The next item for a worker (n: none), rank 0 from its count, the others from the answers.
  std::size_t take(bool counter) {
    std::unique_lock lock(mutex);
    check_interrupt();
    if (counter) return closed || next >= n ? n : next++;
    ++waiting;
    main_wake.notify_one();
    item_ready.wait(lock, [&] { return !answers.empty() || closed; });
    --waiting;
    if (answers.empty()) return n;
    const std::size_t i = answers.front();
    answers.pop_front();
    return i;
  }
  void work(bool counter, const std::function<void(std::size_t)>& body) {
    for (;;) {
      const std::size_t i = take(counter);
      if (i >= n) break;
      try {
        body(i);
      } catch (...) {
        std::lock_guard lock(mutex);
        fail(std::current_exception());
        break;
      }
      std::lock_guard lock(mutex);
      ran.push_back(i);
    }
    std::lock_guard lock(mutex);
    --running;
    main_wake.notify_one();
  }
};

// Rank 0's main thread: answers every other rank's claims from the count until each has been
// told that none is left and this rank's workers have finished, or until a failure here.
void serve_claims(SharedItems& s, int size) {
  unsigned char claim = 0;
  MPI_Request request = MPI_REQUEST_NULL;
  int told = 0;  // ranks answered "none left"
  PollInterval poll;
  check(MPI_Irecv(&claim, 1, MPI_BYTE, MPI_ANY_SOURCE, kClaimTag, MPI_COMM_WORLD, &request),
        "MPI_Irecv");
  std::unique_lock lock(s.mutex);
  while ((s.running > 0 || told < size - 1) && !s.error) {
    s.check_interrupt();
    if (request == MPI_REQUEST_NULL) {  // every other rank told: wait for this rank's workers
      s.main_wake.wait_for(lock, kLongestPoll);
      continue;
    }
    lock.unlock();
    int arrived = 0;
    MPI_Status status;
    check(MPI_Test(&request, &arrived, &status), "MPI_Test");
    lock.lock();
    if (!arrived) {
      s.main_wake.wait_for(lock, poll.next());
      continue;
    }
    poll.arrived();
    const std::uint64_t item = s.closed || s.next >= s.n ? s.n : s.next++;
    told += item == s.n;
    lock.unlock();
    check(MPI_Send(&item, 1, MPI_UINT64_T, status.MPI_SOURCE, kItemTag, MPI_COMM_WORLD),
          "MPI_Send");
    if (told < size - 1) {
      check(MPI_Irecv(&claim, 1, MPI_BYTE, MPI_ANY_SOURCE, kClaimTag, MPI_COMM_WORLD, &request),
            "MPI_Irecv");
    }
    lock.lock();
  }
  lock.unlock();
  if (request != MPI_REQUEST_NULL) {  // left on a failure: the program stops every rank
    MPI_Cancel(&request);
    MPI_Wait(&request, MPI_STATUS_IGNORE);
  }
}

// A main thread of rank > 0: asks rank 0 for an item whenever a worker waits with none queued,
// one claim at a time, until rank 0 answers "none left" (or a failure here) and the workers end.
void ask_for_items(SharedItems& s) {
  std::uint64_t answer = 0;
  MPI_Request request = MPI_REQUEST_NULL;
  PollInterval poll;
  std::unique_lock lock(s.mutex);
  while (s.running > 0) {
    s.check_interrupt();
    if (request == MPI_REQUEST_NULL && !s.closed &&
        static_cast<std::size_t>(s.waiting) > s.answers.size()) {
      lock.unlock();
      const unsigned char claim = 0;
      check(MPI_Send(&claim, 1, MPI_BYTE, 0, kClaimTag, MPI_COMM_WORLD), "MPI_Send");
      check(MPI_Irecv(&answer, 1, MPI_UINT64_T, 0, kItemTag, MPI_COMM_WORLD, &request),
            "MPI_Irecv");
      poll.arrived();  // the answer comes within a poll of rank 0's
      lock.lock();
    }
    if (request != MPI_REQUEST_NULL) {
      lock.unlock();
      int arrived = 0;
      check(MPI_Test(&request, &arrived, MPI_STATUS_IGNORE), "MPI_Test");
      lock.lock();
      if (arrived) {
        if (answer >= s.n) {
          s.closed = true;
          s.item_ready.notify_all();
        } else {
          s.answers.push_back(answer);
          s.item_ready.notify_one();
        }
        continue;
      }
    }
    // Waiting for an answer, poll; otherwise sleep until a worker wants an item (a worker that
    // waits or finishes wakes this thread), looking for an interrupt now and then.
    s.main_wake.wait_for(lock, request != MPI_REQUEST_NULL ? poll.next() : kLongestPoll);
  }
  lock.unlock();
  if (request != MPI_REQUEST_NULL) {  // left on a failure: the program stops every rank
    MPI_Cancel(&request);
    MPI_Wait(&request, MPI_STATUS_IGNORE);
  }
}

}  // namespace

std::vector<std::size_t> MpiWorld::share_items(std::size_t n, int threads,
                                               const std::function<void(std::size_t)>& body) const {
  const int size = mpi_size();
  if (size == 1) return SingleProcess{}.share_items(n, threads, body);
  const bool counter = mpi_rank() == 0;
  SharedItems s;
  s.n = n;
  s.running = std::max(1, threads);
  std::vector<std::thread> workers;
  for (int t = 0; t < s.running; ++t) workers.emplace_back([&] { s.work(counter, body); });
  try {
    if (counter) {
      serve_claims(s, size);
    } else {
      ask_for_items(s);
    }
  } catch (...) {
    std::lock_guard lock(s.mutex);
    s.fail(std::current_exception());
  }
  for (auto& w : workers) w.join();
  if (s.error) std::rethrow_exception(s.error);
  std::sort(s.ran.begin(), s.ran.end());
  return s.ran;
}

}  // namespace gaitlab::parallel
