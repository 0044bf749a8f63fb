#pragma once
// The viewer's script and style sheet (viewer/, bundled by esbuild), embedded by the build; empty
// when the build had no viewer packages to bundle.
namespace voroswarm::report {

extern const char* const kViewerScript;
extern const char* const kViewerStyle;

}  // namespace voroswarm::report
