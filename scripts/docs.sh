#!/bin/sh
# docs.sh BUILD [--check]: makes the figures and examples of doc/ with the
# tools themselves (make docs). With --check, makes them in BUILD/docs-check
# instead and fails when a committed one differs (make test runs this), so
# the documents cannot drift from the code.
#   doc/figures/walkthrough.png   scenes/walkthrough.xml at 192x128
#   doc/walkthrough.md            the history of pixel 96,96 of that frame,
#                                 between the "explain" markers
#   doc/figures/view-NAME.png     each view of doc/views.md (render-frame --view)
#   doc/figures/mistake-NAME.png  each mistake of doc/mistakes.md (--mistake), and
#                                 mistake-none.png, the right frame; --check also
#                                 fails when a mistake does not change the frame
set -u
build=$1
check=${2:-}
rf=$build/render-frame
out=doc/figures
[ "$check" = --check ] && out=$build/docs-check
mkdir -p "$out"
status=0
"$rf" scenes/walkthrough.xml --size 192x128 --threads 0 --png-level 9 --explain 96,96 -q \
    -o "$out/walkthrough.png.tmp.png" > "$out/walkthrough-explain.txt" || exit 1
mv "$out/walkthrough.png.tmp.png" "$out/walkthrough.png"
# The views: textures.xml for the geometric ones, lights.xml for the terms.
for view in depth normals uv mip overdraw triangles ambient diffuse specular emission; do
    case $view in ambient|diffuse|specular|emission) scene=lights ;; *) scene=textures ;; esac
    "$rf" "scenes/$scene.xml" --size 240x150 --threads 0 --png-level 9 --view "$view" -q \
        -o "$out/view-$view.png.tmp.png" || exit 1
    mv "$out/view-$view.png.tmp.png" "$out/view-$view.png"
    if [ "$check" = --check ] && ! "$build/ffcompare" -q --exact "$out/view-$view.png" "doc/figures/view-$view.png"; then
        echo "docs: doc/figures/view-$view.png is not what the tool makes now (make docs)"
        status=1
    fi
done
# The mistakes, each beside the right frame.
"$rf" scenes/mistakes.xml --threads 0 --png-level 9 -q -o "$out/mistake-none.png.tmp.png" || exit 1
mv "$out/mistake-none.png.tmp.png" "$out/mistake-none.png"
for m in none affine-texturing normals-no-inverse-transpose normals-not-renormalised wrong-winding \
         no-depth-test texture-not-flipped no-mipmaps; do
    if [ "$m" != none ]; then
        "$rf" scenes/mistakes.xml --threads 0 --png-level 9 --mistake "$m" -q -o "$out/mistake-$m.png.tmp.png" || exit 1
        mv "$out/mistake-$m.png.tmp.png" "$out/mistake-$m.png"
        if [ "$check" = --check ] && "$build/ffcompare" -q --exact "$out/mistake-$m.png" "$out/mistake-none.png"; then
            echo "docs: --mistake $m draws the right frame: the mistake is not made"
            status=1
        fi
    fi
    if [ "$check" = --check ] && ! "$build/ffcompare" -q --exact "$out/mistake-$m.png" "doc/figures/mistake-$m.png"; then
        echo "docs: doc/figures/mistake-$m.png is not what the tool makes now (make docs)"
        status=1
    fi
done
# The transcript inside the page, between its markers.
awk -v file="$out/walkthrough-explain.txt" '
    /<!-- explain: begin -->/ { print; print "```"; while ((getline line < file) > 0) print line; print "```"; skip = 1; next }
    /<!-- explain: end -->/ { skip = 0 }
    !skip { print }' doc/walkthrough.md > "$out/walkthrough.md"
if [ "$check" = --check ]; then
    if ! "$build/ffcompare" -q --exact "$out/walkthrough.png" doc/figures/walkthrough.png; then
        echo "docs: doc/figures/walkthrough.png is not what the tool makes now (make docs)"
        status=1
    fi
    if ! cmp -s "$out/walkthrough.md" doc/walkthrough.md; then
        echo "docs: the history in doc/walkthrough.md is not what --explain prints now (make docs):"
        diff doc/walkthrough.md "$out/walkthrough.md" | head -n 10
        status=1
    fi
    [ $status -eq 0 ] && echo "docs: every figure and example in doc/ is what the tools make"
else
    mv "$out/walkthrough.md" doc/walkthrough.md
    rm -f "$out/walkthrough-explain.txt"
    echo "docs: wrote doc/figures/walkthrough.png, view-*.png, mistake-*.png and the history in doc/walkthrough.md"
fi
exit $status
