#pragma once
/**
 * @file state_archive.h
 * @brief The bytes of a run's state for checkpoint and restart (`--checkpoint-every`,
 * `--restart`): one function per stateful class, `void checkpoint(StateArchive& a)`, lists its
 * members once, `a(x_, y_, ...)`, and the same list saves and restores them, so the two cannot
 * drift apart. Values are copied bit for bit (a restarted run repeats the uninterrupted one
 * exactly); the bytes are for the same build on the same machine, not a portable format
 * (apps/session/checkpointing.h refuses a file from another build). Header-only, std and Eigen only.
 *
 * What is copied bitwise: arithmetic types, enums, trivially copyable structs, fixed-size Eigen
 * matrices, and structs that say so with `static constexpr bool checkpoint_bitwise = true;`
 * (aggregates of those: no pointer, no heap member). std::vector, std::string and dynamic Eigen
 * matrices are stored with their sizes; a class with a checkpoint() member is asked for its own.
 */
#include <Eigen/Core>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace pdamp
{
  class StateArchive;

  namespace detail
  {
    template <class T, class = void>
    struct has_checkpoint : std::false_type
    {
    };
    template <class T>
    struct has_checkpoint<T, std::void_t<decltype(std::declval<T&>().checkpoint(std::declval<StateArchive&>()))>>
      : std::true_type
    {
    };

    template <class T, class = void>
    struct declared_bitwise : std::false_type
    {
    };
    template <class T>
    struct declared_bitwise<T, std::enable_if_t<T::checkpoint_bitwise>> : std::true_type
    {
    };

    template <class T>
    struct is_eigen_plain : std::false_type
    {
    };
    template <class S, int R, int C, int O, int MR, int MC>
    struct is_eigen_plain<Eigen::Matrix<S, R, C, O, MR, MC>> : std::true_type
    {
    };

    template <class T>
    constexpr bool is_fixed_eigen()
    {
      if constexpr (is_eigen_plain<T>::value)
        return T::SizeAtCompileTime != Eigen::Dynamic;
      else
        return false;
    }

    template <class T>
    struct is_vector : std::false_type
    {
    };
    template <class T, class A>
    struct is_vector<std::vector<T, A>> : std::true_type
    {
    };
  } // namespace detail

  /** @brief A run's state as bytes: saving appends, loading reads in the same order. */
  class StateArchive
  {
  public:
    /** @brief An empty archive to save into. */
    static StateArchive for_saving() { return StateArchive(false, {}); }
    /** @brief An archive that restores from `bytes` (made by a saving archive of the same build). */
    static StateArchive for_loading(std::string bytes) { return StateArchive(true, std::move(bytes)); }

    bool loading() const noexcept { return loading_; }
    /** @brief The bytes saved so far. */
    const std::string& bytes() const noexcept { return bytes_; }

    /** @brief Save or restore each argument in turn. */
    template <class... T>
    void operator()(T&... values)
    {
      (io(values), ...);
    }

    /**
     * @brief A value that must be equal on both sides (a size, a model's name): saved, and on
     * loading compared, with `what` in the error when it differs (a restart of another case).
     */
    template <class T>
    void expect_equal(const T& value, const char* what)
    {
      T copy = value;
      io(copy);
      if (loading_ && !(copy == value))
        throw std::invalid_argument(std::string("--restart: the checkpoint's ") + what +
                                    " differs from this run's: it was written for another case");
    }

    /** @brief Loading: every byte was used (else the file belongs to another build or case). */
    void expect_end() const
    {
      if (loading_ && at_ != bytes_.size())
        throw std::invalid_argument("--restart: the checkpoint holds more state than this run has: it was written "
                                    "for another case or build");
    }

  private:
    StateArchive(const bool loading, std::string bytes)
      : loading_(loading)
      , bytes_(std::move(bytes))
    {
    }

    void raw(void* data, const std::size_t n)
    {
      if (n == 0)
        return;
      if (!loading_)
      {
        bytes_.append(static_cast<const char*>(data), n);
        return;
      }
      if (bytes_.size() - at_ < n)
        throw std::invalid_argument("--restart: the checkpoint ends early: it was written for another case or "
                                    "build, or is damaged");
      std::memcpy(data, bytes_.data() + at_, n);
      at_ += n;
    }

    std::uint64_t size_of(const std::size_t n)
    {
      std::uint64_t size = n;
      raw(&size, sizeof size);
      if (loading_ && size > bytes_.size() - at_ + 1) // no element is smaller than a byte
        throw std::invalid_argument("--restart: the checkpoint is damaged (a size beyond its end)");
      return size;
    }

    template <class T>
    void io(T& value)
    {
      if constexpr (detail::has_checkpoint<T>::value)
        value.checkpoint(*this);
      else if constexpr (detail::is_eigen_plain<T>::value)
      {
        if constexpr (T::RowsAtCompileTime == Eigen::Dynamic || T::ColsAtCompileTime == Eigen::Dynamic)
        {
          std::int64_t rows = value.rows(), cols = value.cols();
          raw(&rows, sizeof rows);
          raw(&cols, sizeof cols);
          if (loading_)
          {
            if (rows < 0 || cols < 0 || static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) >
                                          (bytes_.size() - at_) / sizeof(typename T::Scalar))
              throw std::invalid_argument("--restart: the checkpoint is damaged (a matrix beyond its end)");
            value.resize(rows, cols);
          }
        }
        raw(value.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(value.size()));
      }
      else if constexpr (detail::is_vector<T>::value)
      {
        using Element          = typename T::value_type;
        const std::uint64_t n  = size_of(value.size());
        if (loading_)
          value.resize(n);
        if constexpr (std::is_same_v<Element, bool>)
          for (std::size_t k = 0; k < n; ++k)
          {
            bool b = value[k];
            raw(&b, sizeof b);
            value[k] = b;
          }
        else if constexpr (std::is_trivially_copyable_v<Element> || detail::declared_bitwise<Element>::value ||
                           detail::is_fixed_eigen<Element>())
          raw(value.data(), sizeof(Element) * n);
        else
          for (auto& element : value)
            io(element);
      }
      else if constexpr (std::is_same_v<T, std::string>)
      {
        const std::uint64_t n = size_of(value.size());
        if (loading_)
          value.resize(n);
        raw(value.data(), n);
      }
      else
      {
        static_assert(std::is_trivially_copyable_v<T> || detail::declared_bitwise<T>::value,
                      "StateArchive: give this type a checkpoint(StateArchive&) member or declare it "
                      "checkpoint_bitwise");
        static_assert(!std::is_pointer_v<T>, "StateArchive: a pointer is not state");
        raw(&value, sizeof value);
      }
    }

    bool        loading_;
    std::string bytes_;
    std::size_t at_ = 0;
  };
} // namespace pdamp
