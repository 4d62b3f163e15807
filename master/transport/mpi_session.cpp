#include "master/transport/mpi_session.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <lz4.h>
#include <mpi.h>

#include "core/bytes.h"
#include "core/serialize.h"

namespace fc {

namespace {
constexpr int kArrivedTag = 7301;  // a renderer's check-in at the frame barrier

// Waits for requests by testing them: for the first 200 microseconds without pause (a frame's
// state and barrier take about that long), then sleeping a little longer each time, up to
// 2 ms, so that a rank waiting for the next frame or scene uses almost no CPU. False when
// `seconds` (> 0) passed first.
bool wait_sleeping(MPI_Request* requests, int count, double seconds) {
  using clock = std::chrono::steady_clock;
  const auto limit = std::chrono::duration<double>(seconds);
  auto t0 = clock::now(), last = t0;
  int done = 0;
  auto pause = std::chrono::microseconds(50);
  for (;;) {
    MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE);
    if (done) return true;
    const auto now = clock::now();
    // Polls are at most 2 ms apart: a far longer gap means this rank itself was stopped, and
    // the others get their full time again (if they died meanwhile, MPI ends this rank too).
    if (seconds > 0.0 && now - last > 0.5 * limit) t0 = now;
    last = now;
    if (seconds > 0.0 && now - t0 > limit) return false;
    if (now - t0 < std::chrono::microseconds(200)) continue;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(2000));
  }
}

void wait_for(const MpiSession& mpi, MPI_Request& request, const MpiWait& wait) {
  if (!wait_sleeping(&request, 1, wait.seconds)) mpi.end_hung(wait);
}

// A chunk of a transfer that has begun: blocking, so MPI progresses it at full speed (progress
// on a non-blocking collective happens only inside MPI calls).
void broadcast_chunk(void* data, std::size_t size) { MPI_Bcast(data, int(size), MPI_BYTE, 0, MPI_COMM_WORLD); }
}  // namespace

// A shared-memory window on this machine, kept and grown as payloads need.
struct MpiSession::SharedWindow {
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Win window = MPI_WIN_NULL;
  std::size_t capacity = 0;
  std::byte* base = nullptr;  // rank 0's segment, as every rank maps it
  ~SharedWindow() {
    if (window != MPI_WIN_NULL) MPI_Win_free(&window);
    if (node != MPI_COMM_NULL) MPI_Comm_free(&node);
  }
};

std::unique_ptr<MpiSession> MpiSession::start_if_launched() {
  const char* world = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!world) world = std::getenv("PMI_SIZE");
  if (!world || std::atoi(world) < 2) return nullptr;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI could not start");
  }
  std::unique_ptr<MpiSession> s(new MpiSession);
  MPI_Comm_rank(MPI_COMM_WORLD, &s->rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &s->size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    s->abort("this MPI gives thread level " + std::to_string(provided) + "; flowcave needs MPI_THREAD_SERIALIZED");
  }
  s->window_ = std::make_unique<SharedWindow>();
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, s->rank_, MPI_INFO_NULL, &s->window_->node);
  int node_size = 0;
  MPI_Comm_size(s->window_->node, &node_size);
  int all_here = node_size == s->size_ ? 1 : 0;  // the same answer on every rank: a collective decides
  MPI_Allreduce(MPI_IN_PLACE, &all_here, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  // FLOWCAVE_MPI_SHARED_MEMORY=0 sends everything through MPI_Bcast, as between machines (tests).
  const char* shared = std::getenv("FLOWCAVE_MPI_SHARED_MEMORY");
  s->one_machine_ = all_here != 0 && !(shared && std::string(shared) == "0");
  // Every rank's host, for the messages that name a hung rank's node.
  char host[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(host, &length);
  std::vector<char> all(std::size_t(s->size_) * MPI_MAX_PROCESSOR_NAME);
  MPI_Allgather(host, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, all.data(), MPI_MAX_PROCESSOR_NAME, MPI_CHAR, MPI_COMM_WORLD);
  for (int r = 0; r < s->size_; ++r) s->nodes_.emplace_back(all.data() + std::size_t(r) * MPI_MAX_PROCESSOR_NAME);
  return s;
}

MpiSession::~MpiSession() {
  window_.reset();
  MPI_Finalize();
}

std::span<const std::byte> MpiSession::share_on_machine(const std::byte* data, std::size_t size, const MpiWait& wait) const {
  SharedWindow& w = *window_;
  barrier(wait);  // nobody still reads the window's last contents
  if (size > w.capacity) {  // every rank knows the size: growing is collective
    if (w.window != MPI_WIN_NULL) MPI_Win_free(&w.window);
    const std::size_t capacity = std::max(size, w.capacity * 2);
    void* mine = nullptr;
    // Rank 0 of the world is rank 0 of its machine's communicator (split keyed by world rank).
    MPI_Win_allocate_shared(MPI_Aint(rank_ == 0 ? capacity : 0), 1, MPI_INFO_NULL, w.node, &mine, &w.window);
    MPI_Aint segment = 0;
    int unit = 0;
    void* base = nullptr;
    MPI_Win_shared_query(w.window, 0, &segment, &unit, &base);
    w.base = static_cast<std::byte*>(base);
    w.capacity = capacity;
  }
  if (rank_ == 0 && size) std::memcpy(w.base, data, size);
  barrier(wait);  // written
  return {w.base, size};
}

std::span<const std::byte> MpiSession::broadcast_view(const std::vector<std::byte>& bytes, bool compress, const MpiWait& first,
                                                      const MpiWait& wait) const {
  std::uint64_t size = bytes.size();
  broadcast_raw(&size, sizeof size, first);
  if (one_machine_ && size >= (std::uint64_t(1) << 20)) return share_on_machine(bytes.data(), std::size_t(size), wait);
  // Rank 0 only reads its bytes: broadcast() changes the vector on the other ranks alone.
  std::vector<std::byte>& buffer = rank_ == 0 ? const_cast<std::vector<std::byte>&>(bytes) : inbox_;
  broadcast(buffer, compress, std::size_t(32) << 20, wait);
  return {buffer.data(), buffer.size()};
}

void MpiSession::broadcast_raw(void* data, std::size_t size, const MpiWait& wait) const {
  MPI_Request r;
  MPI_Ibcast(data, int(size), MPI_BYTE, 0, MPI_COMM_WORLD, &r);
  wait_for(*this, r, wait);
}

void MpiSession::broadcast(std::vector<std::byte>& bytes, bool compress, std::size_t chunk, const MpiWait& wait) const {
  std::uint64_t header[3] = {bytes.size(), compress ? 1u : 0u, chunk};
  broadcast_raw(header, sizeof header, wait);
  const std::uint64_t total = header[0];
  compress = header[1] != 0;
  chunk = std::size_t(header[2]);
  if (one_machine_ && total >= (std::uint64_t(1) << 20)) {
    const std::span<const std::byte> view = share_on_machine(bytes.data(), std::size_t(total), wait);
    if (rank_ != 0) bytes.assign(view.begin(), view.end());
    return;
  }
  if (rank_ != 0) bytes.resize(total);
  std::vector<char> packed(static_cast<std::size_t>(LZ4_compressBound(int(chunk))));
  for (std::uint64_t at = 0; at < total; at += chunk) {
    const std::size_t n = std::size_t(std::min<std::uint64_t>(chunk, total - at));
    if (!compress) {
      broadcast_chunk(bytes.data() + at, n);
      continue;
    }
    std::uint64_t packed_size = 0;
    if (rank_ == 0) {
      packed_size = std::uint64_t(LZ4_compress_default(reinterpret_cast<const char*>(bytes.data() + at), packed.data(), int(n), int(packed.size())));
    }
    broadcast_chunk(&packed_size, sizeof packed_size);
    broadcast_chunk(packed.data(), std::size_t(packed_size));
    if (rank_ != 0) {
      const int got = LZ4_decompress_safe(packed.data(), reinterpret_cast<char*>(bytes.data() + at), int(packed_size), int(n));
      if (got != int(n)) abort("rank " + std::to_string(rank_) + ": a compressed broadcast chunk is damaged");
    }
  }
}

void MpiSession::barrier(const MpiWait& wait) const {
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  wait_for(*this, r, wait);
}

void MpiSession::frame_barrier(std::uint64_t frame, const MpiWait& wait) const {
  std::uint8_t go = 1;
  if (rank_ == 0) {
    // Check-ins by point-to-point messages, so rank 0 knows exactly who has not arrived.
    std::vector<MPI_Request> arrived(std::size_t(size_ - 1));
    std::vector<std::uint64_t> frames(std::size_t(size_ - 1));
    for (int r = 1; r < size_; ++r)
      MPI_Irecv(&frames[std::size_t(r - 1)], 1, MPI_UINT64_T, r, kArrivedTag, MPI_COMM_WORLD, &arrived[std::size_t(r - 1)]);
    if (!wait_sleeping(arrived.data(), size_ - 1, wait.seconds)) {
      std::string late;
      for (int r = 1; r < size_; ++r) {
        int done = 0;
        MPI_Test(&arrived[std::size_t(r - 1)], &done, MPI_STATUS_IGNORE);
        if (!done) late += (late.empty() ? "" : ", ") + std::string("rank ") + std::to_string(r) + " (node " + node_of(r) + ")";
      }
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.1f", wait.seconds);
      abort(late + " did not reach the barrier of frame " + std::to_string(frame) + " within " + seconds +
            " s (the display's \"frame_timeout\"): stopped, a stuck driver or a frozen node? Ending the job");
    }
    MPI_Request r;
    MPI_Ibcast(&go, 1, MPI_BYTE, 0, MPI_COMM_WORLD, &r);
    wait_for(*this, r, {wait.seconds, "the renderers to hear the frame barrier end"});
    return;
  }
  MPI_Request sent;
  MPI_Isend(&frame, 1, MPI_UINT64_T, 0, kArrivedTag, MPI_COMM_WORLD, &sent);
  MPI_Request r;
  MPI_Ibcast(&go, 1, MPI_BYTE, 0, MPI_COMM_WORLD, &r);
  // Rank 0 names the late ranks first; only a master that is itself stopped leaves this wait
  // to run out.
  const MpiWait master{2.0 * wait.seconds + 1.0, "the end of the frame barrier"};
  if (!wait_sleeping(&sent, 1, master.seconds)) end_hung(master);
  wait_for(*this, r, master);
}

void MpiSession::end_hung(const MpiWait& wait) const {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", wait.seconds);
  if (rank_ == 0) abort(std::string("waited ") + seconds + " s for " + wait.what + " in vain: a renderer is not responding; ending the job");
  abort("no word from the master (rank 0, node " + node_of(0) + ") for " + seconds + " s while waiting for " + wait.what +
        ": it (or a rank relaying for it) has stopped: a hung process, a stuck driver or a frozen node? Ending the job");
}

std::vector<std::string> MpiSession::gather(const std::string& text) const {
  int n = int(text.size());
  std::vector<int> sizes(static_cast<std::size_t>(size_));
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(size_), 0);
  int total = 0;
  for (int i = 0; i < size_; ++i) offsets[std::size_t(i)] = total, total += sizes[std::size_t(i)];
  std::vector<char> all(static_cast<std::size_t>(std::max(total, 1)));
  MPI_Gatherv(text.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  if (rank_ == 0)
    for (int i = 0; i < size_; ++i) out.emplace_back(all.data() + offsets[std::size_t(i)], std::size_t(sizes[std::size_t(i)]));
  return out;
}

void MpiSession::abort(const std::string& why) const {
  if (nodes_.empty()) std::fprintf(stderr, "flowcave: rank %d: %s\n", rank_, why.c_str());
  else std::fprintf(stderr, "flowcave: rank %d (node %s): %s\n", rank_, nodes_[std::size_t(rank_)].c_str(), why.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

void MpiSession::check_same_build(const std::string& identity) const {
  const std::vector<std::string> all = gather(identity);
  int ok = 1;
  std::string why;
  if (rank_ == 0) {
    for (int i = 1; i < size_; ++i)
      if (all[std::size_t(i)] != all[0]) {
        ok = 0;
        why = "rank " + std::to_string(i) + " runs '" + all[std::size_t(i)] + "', rank 0 runs '" + all[0] + "': ranks with different flowcave builds or scene formats do not start together";
        break;
      }
  }
  broadcast_raw(&ok, sizeof ok);
  if (!ok) {
    if (rank_ == 0) abort(why);
    barrier();  // rank 0 aborts the job
  }
}

std::string flowcave_identity() {
  std::string id = "flowcave built " __DATE__ " " __TIME__ ", scene format " + std::to_string(kSerializationVersion);
  // A tag of the build's own (packagers; the test that mixed builds refuse to start together).
  if (const char* tag = std::getenv("FLOWCAVE_BUILD_TAG"); tag && *tag) id += ", tag " + std::string(tag);
  return id;
}

}  // namespace fc
