#pragma once
/**
 * @file work_queue.h
 * @brief What a parallel sweep needs from MPI, without MPI in the header: a queue that hands
 * out work items to whichever rank asks next, messages of numbers to rank 0, and collectives
 * that wait without spinning.
 *
 * OpenMPI waits in a blocking call by polling at full speed, so a rank with no work left would
 * burn a core until the slowest rank finished. Every wait here is a non-blocking operation tested
 * every `idle_poll` with a sleep in between; only creating and freeing a queue block, and the
 * sweep does both where the ranks arrive together (after building the same structure, after a
 * barrier_idly()). With one rank (no mpirun) nothing here calls MPI: the queue is a plain
 * counter and the collectives return their input.
 */
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace pdamp
{
  /** @brief Sleep between two tests of a pending operation: short against a point's seconds,
   * long enough that a waiting rank's CPU use is negligible. */
  constexpr std::chrono::milliseconds idle_poll{5};

  /**
   * @brief The items 0..n-1, each handed to exactly one rank, in increasing order, to whichever
   * rank asks next. Under MPI the next item's index is a counter in a one-sided window on rank 0,
   * advanced atomically (MPI_Fetch_and_op), so no rank has to answer the others' requests.
   */
  class WorkQueue
  {
  public:
    /** @brief Collective over the ranks when MPI runs several; a local counter otherwise. */
    explicit WorkQueue(std::size_t n_items);
    /** @brief Frees the window: collective, so every rank must get here (see finish()). */
    ~WorkQueue();
    WorkQueue(const WorkQueue&)            = delete;
    WorkQueue& operator=(const WorkQueue&) = delete;

    /** @brief The next item nobody has taken, empty when none is left or the queue is closed. */
    std::optional<std::size_t> take();

    /** @brief Every later take(), on any rank, finds the queue empty (a failed point stops the sweep). */
    void close();

  private:
    struct Window;
    std::size_t             n_items_;
    std::size_t             next_local_ = 0; ///< the counter without MPI
    std::unique_ptr<Window> window_;         ///< the counter under MPI, null without
  };

  /** @brief Messages of numbers from the ranks to rank 0, sent without waiting. */
  class MessagesToRoot
  {
  public:
    MessagesToRoot();
    /** @brief Completes the sends still pending (polled), so that no buffer is freed in flight. */
    ~MessagesToRoot();
    MessagesToRoot(const MessagesToRoot&)            = delete;
    MessagesToRoot& operator=(const MessagesToRoot&) = delete;

    /** @brief Send `message` to rank 0 (from another rank); the buffer is kept until it has left. */
    void send(std::vector<double> message);

    /**
     * @brief On rank 0: hand every message that has arrived to `on_message(source rank,
     * message)`, in the order each rank sent them; returns how many. Nothing on other ranks.
     */
    std::size_t receive(const std::function<void(unsigned int, std::vector<double>&&)>& on_message);

    /** @brief True when every message this rank sent has left its buffers. */
    bool all_sent();

  private:
    struct Pending;
    std::vector<std::unique_ptr<Pending>> pending_;
  };

  /**
   * @brief Wait until `done()` is true, calling `while_waiting` (when set) and sleeping
   * `idle_poll` between two tries.
   */
  void wait_idly(const std::function<bool()>& done, const std::function<void()>& while_waiting = {});

  /** @brief The largest `value` over the ranks, on every rank, waiting idly (see wait_idly()). */
  int max_over_ranks_idly(int value, const std::function<void()>& while_waiting = {});

  /** @brief Every rank's `mine` (the same size on every rank), rank by rank, on every rank,
   * waiting idly. */
  std::vector<double> gather_from_ranks_idly(const std::vector<double>& mine,
                                             const std::function<void()>& while_waiting = {});

  /** @brief A barrier that waits idly. */
  void barrier_idly(const std::function<void()>& while_waiting = {});

  /** @brief Rank 0's values on every rank (root_values is read on rank 0 only), waiting idly. */
  std::vector<double> broadcast_from_root_idly(const std::vector<double>&  root_values,
                                               const std::function<void()>& while_waiting = {});
} // namespace pdamp
