# The report in a browser, and image regression tests of what TagMesh draws: rendered views
# of a fitted surface and slice pictures compared with baselines of TagMesh's own output
# (Testing/Data/Baseline, regenerated only by scripts/update-baselines.sh) with explicit
# tolerances. Run under xvfb-run (scripts/test.sh does).
set(example ${PROJECT_SOURCE_DIR}/ExampleData)
set(work ${PROJECT_BINARY_DIR}/Testing/report)
# itkTestDriver writes its .base/.test/.diff pictures of a failure next to the baseline: it
# compares against copies in the build tree, so the source tree stays clean.
set(baseline ${work}/baseline)
foreach(b fit_anterior fit_lateral fit_base seg_SA04_f00 seg_LA01_f00)
  configure_file(${PROJECT_SOURCE_DIR}/Testing/Data/Baseline/${b}.png ${baseline}/${b}.png COPYONLY)
endforeach()

find_program(TAGMESH_CHROMIUM NAMES chromium chromium-browser)
add_test(NAME Report.LoadsInHeadlessChromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-report.sh $<TARGET_FILE:tagmesh> ${example} ${work}/chromium
    "${TAGMESH_CHROMIUM}")
set_tests_properties(Report.LoadsInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS display)

find_program(ITK_TEST_DRIVER itkTestDriver REQUIRED)
# Tolerances: intensity 10 of 255 (anti-aliasing and driver rounding), a neighbour radius of
# 1 pixel, and at most 0.5 % of the pixels beyond both.
set(tolerances --compareIntensityTolerance 10 --compareRadiusTolerance 1 --compareNumberOfPixelsTolerance 800)
add_test(NAME Regression.FittedSurfaceViews
  COMMAND ${ITK_TEST_DRIVER}
    --compare ${work}/views/fit/views/anterior.png ${baseline}/fit_anterior.png
    --compare ${work}/views/fit/views/lateral.png ${baseline}/fit_lateral.png
    --compare ${work}/views/fit/views/base.png ${baseline}/fit_base.png
    ${tolerances}
    $<TARGET_FILE:tagmesh> -q fit --contours ${example}/study/truth/contours.csv --no-fem -o ${work}/views/fit)
set(overlayTolerances --compareIntensityTolerance 10 --compareRadiusTolerance 1 --compareNumberOfPixelsTolerance 1800)
add_test(NAME Regression.SliceOverlays
  COMMAND ${ITK_TEST_DRIVER}
    --compare ${work}/overlays/seg/slices/SA04_f00.png ${baseline}/seg_SA04_f00.png
    --compare ${work}/overlays/seg/slices/LA01_f00.png ${baseline}/seg_LA01_f00.png
    ${overlayTolerances}
    $<TARGET_FILE:tagmesh> -q segment ${example}/study --no-markers -o ${work}/overlays/seg)
set_tests_properties(Regression.FittedSurfaceViews Regression.SliceOverlays PROPERTIES TIMEOUT 300 LABELS display)
