#pragma once
/// @file stage_timer.h  Adds the wall time of a scope to one StageTimes entry.
#include <omp.h>

namespace tsunamix::sph
{
  struct StageTimer
  {
    double &target;
    double  start = omp_get_wtime();
    ~StageTimer() { target += omp_get_wtime() - start; }
  };
} // namespace tsunamix::sph
