#pragma once
// What a build is: the release (DRPACK_VERSION, from the project's version) and the commit it was
// built from, which every output records beside the case's hash so that a run can be reproduced.
namespace drpack {
// The commit's short hash, with "-dirty" where tracked files differed from it; "unknown" for a
// build outside a git clone. Defined in a source that the build writes (cmake/WriteCommit.cmake).
const char* build_commit();
}  // namespace drpack
