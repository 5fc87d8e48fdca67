#pragma once
/// @file version.h  The `git describe` of the built tree (generated at build time).
namespace tsunamix
{
  const char *version();
}
#define TSUNAMIX_VERSION (::tsunamix::version())
