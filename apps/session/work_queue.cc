// The one translation unit of the parallel sweep that calls MPI (apps/session/work_queue.h). <mpi.h>
// directly: the deal.II headers would add ~13 s of compile time for nothing used here.
#include "apps/session/work_queue.h"

#include "apps/session/mpi_session.h"

#include <mpi.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

namespace pdamp
{
  namespace
  {
    /// Our point-to-point messages, on a communicator of their own (no other library's traffic).
    constexpr int message_tag = 1;

    void check(const int code, const char* what)
    {
      if (code != MPI_SUCCESS)
        throw std::runtime_error(std::string(what) + " failed (MPI error " + std::to_string(code) + ")");
    }

    bool several_ranks() { return mpi_size() > 1; }

    /// Wait idly for one non-blocking request.
    void wait_for(MPI_Request& request, const std::function<void()>& while_waiting)
    {
      wait_idly(
        [&] {
          int complete = 0;
          check(MPI_Test(&request, &complete, MPI_STATUS_IGNORE), "MPI_Test");
          return complete != 0;
        },
        while_waiting);
    }
  } // namespace

  struct WorkQueue::Window
  {
    MPI_Win       win     = MPI_WIN_NULL;
    std::int64_t* counter = nullptr; ///< the window's memory: on rank 0 only
  };

  WorkQueue::WorkQueue(const std::size_t n_items)
    : n_items_(n_items)
  {
    if (!several_ranks())
      return;
    window_                    = std::make_unique<Window>();
    const bool      root       = mpi_rank() == 0;
    const MPI_Aint  bytes      = root ? static_cast<MPI_Aint>(sizeof(std::int64_t)) : 0;
    check(MPI_Win_allocate(bytes, sizeof(std::int64_t), MPI_INFO_NULL, MPI_COMM_WORLD, &window_->counter,
                           &window_->win),
          "MPI_Win_allocate");
    if (root)
    {
      // The window's memory may be separate from what the atomics see: store under a lock.
      check(MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, window_->win), "MPI_Win_lock");
      *window_->counter = 0;
      check(MPI_Win_unlock(0, window_->win), "MPI_Win_unlock");
    }
    barrier_idly(); // nobody takes an item before the counter is zero
  }

  WorkQueue::~WorkQueue()
  {
    if (window_ && window_->win != MPI_WIN_NULL)
      MPI_Win_free(&window_->win);
  }

  namespace
  {
    /// Add `increment` to the counter on rank 0 and return what it held before.
    std::int64_t fetch_and_add(MPI_Win win, std::int64_t increment)
    {
      std::int64_t before = 0;
      check(MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win), "MPI_Win_lock");
      check(MPI_Fetch_and_op(&increment, &before, MPI_INT64_T, 0, 0, MPI_SUM, win), "MPI_Fetch_and_op");
      check(MPI_Win_unlock(0, win), "MPI_Win_unlock");
      return before;
    }
  } // namespace

  std::optional<std::size_t> WorkQueue::take()
  {
    std::size_t item = next_local_;
    if (window_)
      item = static_cast<std::size_t>(fetch_and_add(window_->win, 1));
    else
      next_local_ = std::min(next_local_ + 1, n_items_);
    if (item >= n_items_)
      return std::nullopt;
    return item;
  }

  void WorkQueue::close()
  {
    // Past the end for everyone: whatever the counter holds, adding n leaves it at n or above.
    if (window_)
      (void)fetch_and_add(window_->win, static_cast<std::int64_t>(n_items_));
    next_local_ = n_items_;
  }

  struct MessagesToRoot::Pending
  {
    std::vector<double> buffer;
    MPI_Request         request = MPI_REQUEST_NULL;
  };

  namespace
  {
    /// The messages' communicator: created (collectively) on first use, freed by MPI_Finalize.
    MPI_Comm messages_comm = MPI_COMM_NULL;
  } // namespace

  MessagesToRoot::MessagesToRoot()
  {
    if (several_ranks() && messages_comm == MPI_COMM_NULL)
      check(MPI_Comm_dup(MPI_COMM_WORLD, &messages_comm), "MPI_Comm_dup");
  }

  MessagesToRoot::~MessagesToRoot()
  {
    // The sweep waits for all_sent() before it ends; a send still pending here means this rank
    // is unwinding from an error. Rank 0 may never receive it, so waiting could hang: let MPI
    // finish it on its own and leave the buffer allocated for it.
    for (auto& p : pending_)
      if (p->request != MPI_REQUEST_NULL)
      {
        MPI_Request_free(&p->request);
        (void)p.release();
      }
  }

  void MessagesToRoot::send(std::vector<double> message)
  {
    if (!several_ranks() || mpi_rank() == 0)
      throw std::logic_error("MessagesToRoot::send: only ranks other than 0 send to rank 0");
    auto p    = std::make_unique<Pending>();
    p->buffer = std::move(message);
    check(MPI_Isend(p->buffer.data(), static_cast<int>(p->buffer.size()), MPI_DOUBLE, 0, message_tag, messages_comm,
                    &p->request),
          "MPI_Isend");
    pending_.push_back(std::move(p));
  }

  std::size_t MessagesToRoot::receive(const std::function<void(unsigned int, std::vector<double>&&)>& on_message)
  {
    if (!several_ranks() || mpi_rank() != 0)
      return 0;
    std::size_t n = 0;
    for (;;)
    {
      int        arrived = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, message_tag, messages_comm, &arrived, &status), "MPI_Iprobe");
      if (arrived == 0)
        return n;
      int size = 0;
      check(MPI_Get_count(&status, MPI_DOUBLE, &size), "MPI_Get_count");
      std::vector<double> message(static_cast<std::size_t>(size));
      // The probed message: MPI keeps the order of one source's messages on one tag.
      check(MPI_Recv(message.data(), size, MPI_DOUBLE, status.MPI_SOURCE, message_tag, messages_comm,
                     MPI_STATUS_IGNORE),
            "MPI_Recv");
      on_message(static_cast<unsigned int>(status.MPI_SOURCE), std::move(message));
      ++n;
    }
  }

  bool MessagesToRoot::all_sent()
  {
    for (auto it = pending_.begin(); it != pending_.end();)
    {
      int complete = 0;
      check(MPI_Test(&(*it)->request, &complete, MPI_STATUS_IGNORE), "MPI_Test");
      it = complete != 0 ? pending_.erase(it) : it + 1;
    }
    return pending_.empty();
  }

  void wait_idly(const std::function<bool()>& done, const std::function<void()>& while_waiting)
  {
    while (!done())
    {
      if (while_waiting)
        while_waiting();
      std::this_thread::sleep_for(idle_poll);
    }
  }

  int max_over_ranks_idly(const int value, const std::function<void()>& while_waiting)
  {
    if (!several_ranks())
      return value;
    int         result  = value;
    MPI_Request request = MPI_REQUEST_NULL;
    check(MPI_Iallreduce(&value, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &request), "MPI_Iallreduce");
    wait_for(request, while_waiting);
    return result;
  }

  std::vector<double> gather_from_ranks_idly(const std::vector<double>&  mine,
                                             const std::function<void()>& while_waiting)
  {
    if (!several_ranks())
      return mine;
    std::vector<double> all(mine.size() * mpi_size());
    MPI_Request         request = MPI_REQUEST_NULL;
    check(MPI_Iallgather(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(),
                         static_cast<int>(mine.size()), MPI_DOUBLE, MPI_COMM_WORLD, &request),
          "MPI_Iallgather");
    wait_for(request, while_waiting);
    return all;
  }

  std::vector<double> broadcast_from_root_idly(const std::vector<double>& root_values,
                                               const std::function<void()>& while_waiting)
  {
    if (!several_ranks())
      return root_values;
    // The length first, so that the others can size their buffer.
    double      n       = static_cast<double>(root_values.size());
    MPI_Request request = MPI_REQUEST_NULL;
    check(MPI_Ibcast(&n, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast");
    wait_for(request, while_waiting);
    std::vector<double> values = mpi_rank() == 0 ? root_values : std::vector<double>(static_cast<std::size_t>(n));
    if (!values.empty())
    {
      check(MPI_Ibcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD, &request),
            "MPI_Ibcast");
      wait_for(request, while_waiting);
    }
    return values;
  }

  void barrier_idly(const std::function<void()>& while_waiting)
  {
    if (!several_ranks())
      return;
    MPI_Request request = MPI_REQUEST_NULL;
    check(MPI_Ibarrier(MPI_COMM_WORLD, &request), "MPI_Ibarrier");
    wait_for(request, while_waiting);
  }
} // namespace pdamp
