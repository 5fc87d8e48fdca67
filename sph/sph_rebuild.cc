/**
 * @file sph_rebuild.cc
 * SphSystem, the pair-list rebuild: the decision (from the displacement
 * bound of the last evaluation), the compaction, the distribution over the
 * ranks (distribution.h), the ghosts and the pair lists; between rebuilds
 * the halo exchange (docs/theory.md, "Parallel SPH"). The passes are in
 * sph_system.cc, the open boundaries in open_boundaries.cc, checkpoints in
 * checkpoint.cc.
 */
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "common/errors.h"
#include "sph/sph_system.h"
#include "sph/stage_timer.h"

namespace tsunamix::sph
{
  using Timer = StageTimer;

  template <int dim>
  void SphSystem<dim>::rebuild(const bool at_build_positions)
  {
    distribution_.measure_speeds(P, owned, list, compute_seconds());
    P.resize(owned); // drop the ghosts
    if (!at_build_positions)
      {
        // buffer particles born since the last build join (their owner may
        // differ: the distribution below migrates them)
        if (open.take_pending(P))
          owned = P.size();
        // particles that left since the last build go; the rest start a new list
        std::vector<std::uint32_t> keep;
        keep.reserve(owned);
        for (std::size_t i = 0; i < owned; ++i)
          if (P.kind[i] != gone)
            keep.push_back(static_cast<std::uint32_t>(i));
        if (keep.size() != owned)
          P.permute(keep);
        owned = P.size();
        periodic.wrap(P, owned);
        for (int d = 0; d < dim; ++d)
          P.x_build[d] = P.x[d];
      }
    list.offsets.clear(); // the old lists index the old layout
    distribute_and_list(size > 1 && !distribution_.partitioned(),
                        Distribution<dim>::work_weights(P, owned, list));
    double imb = size > 1 ? distribution_.predicted_imbalance(P, owned, list) : 1.0;
    bool   rep = false;
    if (size > 1 && imb > distribution_.imbalance_threshold())
      {
        // the water (or the machine) moved the load: new Zoltan cuts from the
        // new lists' weights, part sizes in proportion to the ranks' speeds
        const auto w = Distribution<dim>::work_weights(P, owned, list);
        P.resize(owned);
        list.offsets.clear();
        distribute_and_list(true, w);
        imb = distribution_.predicted_imbalance(P, owned, list);
        rep = true;
      }
    distribution_.record(list.n_builds(), imb, rep, compute_seconds());
    // overlapped fluid after near-end rebirths on any rank (the same decision everywhere)
    int reborn_near = open.take_absorb_due() ? 1 : 0;
    if (n_ranks() > 1)
      MPI_Allreduce(MPI_IN_PLACE, &reborn_near, 1, MPI_INT, MPI_MAX, communicator());
    open.absorb_overlapped_fluid(P, owned, list, reborn_near != 0);
  }

  template <int dim>
  void SphSystem<dim>::rebuild_if_needed()
  {
    bool need = rebuild_next || list.offsets.size() != owned + 1;
    if (collective_check)
      {
        // the last step was longer than the bound assumed: ask every rank
        int flags[2];
        {
          Timer t{times_.neighbour_search};
          flags[0] = need || list.moved_beyond(P, owned, skin);
          flags[1] = escaped;
        }
        {
          Timer t{times_.exchange};
          MPI_Allreduce(MPI_IN_PLACE, flags, 2, MPI_INT, MPI_MAX, comm);
        }
        if (flags[1])
          throw NumericalFailure("SPH: fluid particles escaped the domain (through a wall or "
                                 "beyond the walls' extent)");
        need = flags[0];
      }
    else if (!need)
      {
        Timer t{times_.neighbour_search};
        if (list.moved_beyond(P, owned, skin))
          throw std::logic_error("SPH: a particle moved beyond the pair-list skin although "
                                 "the displacement bound said it could not (a bug)");
      }
    if (need)
      {
        // an escaped particle must not reach the cell grid: check first
        int e = escaped;
        {
          Timer t{times_.exchange};
          MPI_Allreduce(MPI_IN_PLACE, &e, 1, MPI_INT, MPI_MAX, comm);
        }
        if (e)
          throw NumericalFailure("SPH: fluid particles escaped the domain (through a wall or "
                                 "beyond the walls' extent)");
        rebuild(false);
      }
    else
      exchange_ghosts();
  }

  template <int dim>
  void SphSystem<dim>::distribute_and_list(const bool repartition, const std::vector<float> &weight)
  {
    const double R = W.support + skin;
    if (size > 1)
      {
        Timer t{times_.balance};
        distribution_.migrate(P, owned, R, repartition, weight);
        owned = P.size();
      }
    {
      Timer t{times_.neighbour_search};
      list.sort(P, R, false);
    }
    distribution_.append_ghosts(P, owned, R, times_);
    periodic.append(P, owned, W.support + skin); // after the ghosts
    Timer t{times_.neighbour_search};
    list.build(P, owned, R);
    mark_near_wall();
  }

  template <int dim>
  void SphSystem<dim>::mark_near_wall()
  {
    // log-law walls: which owned particles have a surface wall particle in
    // their list (only those evaluate the wall terms, fluid_pass)
    near_wall.assign(owned, 0);
    if (prm.wall_condition == WallCondition::log_law)
      {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < owned; ++i)
          for (std::uint64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
            {
              const std::uint32_t j = list.neighbours[k];
              bool                surface = false;
              for (int d = 0; d < dim; ++d)
                surface |= P.normal[d][j] != 0.0;
              if (P.kind[j] == wall && surface)
                {
                  near_wall[i] = 1;
                  break;
                }
            }
      }
  }

  template <int dim>
  double SphSystem<dim>::compute_seconds() const
  {
    return times_.fluid + times_.wall + times_.integrate + times_.neighbour_search;
  }

  template <int dim>
  void SphSystem<dim>::exchange_ghosts()
  {
    Timer t{times_.exchange};
    // with open boundaries kinds change between rebuilds (buffer <-> fluid,
    // inlet <-> dormant, gone): the ghosts take their owner's
    distribution_.update_ghosts(P, owned, prm.mixing_length_outer_layer, !open.boundaries().empty());
    // a ghost beyond the open end has left (its owner marked it gone)
    const double outflow_x = open.outflow_x();
    for (std::size_t i = owned; i < P.size(); ++i)
      if (P.kind[i] == fluid && P.x[0][i] > outflow_x)
        P.kind[i] = gone;
    periodic.refresh(P);
  }

  template void SphSystem<2>::rebuild(bool);
  template void SphSystem<3>::rebuild(bool);
  template void SphSystem<2>::rebuild_if_needed();
  template void SphSystem<3>::rebuild_if_needed();
  template void SphSystem<2>::distribute_and_list(bool, const std::vector<float> &);
  template void SphSystem<3>::distribute_and_list(bool, const std::vector<float> &);
  template void SphSystem<2>::mark_near_wall();
  template void SphSystem<3>::mark_near_wall();
  template double SphSystem<2>::compute_seconds() const;
  template double SphSystem<3>::compute_seconds() const;
  template void SphSystem<2>::exchange_ghosts();
  template void SphSystem<3>::exchange_ghosts();
} // namespace tsunamix::sph
