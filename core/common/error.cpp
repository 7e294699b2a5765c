#include "common/error.h"
// Out-of-line anchor so that the error types have one home for their vtables.
namespace pfslam {}
