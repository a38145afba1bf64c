#pragma once
// Why an output file could not be written, as the error message says it: the system's reason
// (ENOSPC: "no space left on device") rather than "unknown VTK error" or a bare "cannot write".
#include <string>

namespace spherule {

// errno's text in the message style (lower case first letter): "no space left on device".
std::string systemErrorText(int errnoValue);

// The reason of a failed vtkXMLWriter::Write: a full disk (VTK's OutOfDiskSpaceError, or the
// errno it stores as its error code for a failed stream), else VTK's first error message,
// else the errno at the failure, else VTK's error code.
std::string vtkWriteFailure(unsigned long vtkErrorCode, const std::string& vtkMessage, int errnoValue);

}  // namespace spherule
