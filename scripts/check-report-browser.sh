#!/usr/bin/env bash
# Render a loadhq report in headless Chromium and check that it reads
# cleanly (issue 14 item 2), at 1400 px and at 800 px wide:
#   - every <img> decodes (naturalWidth > 0; lazy figures are made eager first),
#   - the page logs nothing to the console,
#   - the page never scrolls sideways (document.documentElement.scrollWidth
#     <= clientWidth); if it does, the widest element that sticks out (and is
#     not inside a box that scrolls or clips) is named,
#   - the sections are there;
#   - the page is not endless: its height (document.documentElement.scrollHeight,
#     every fold as the page opens it) is printed and must not exceed
#     MAX_HEIGHT_PX (default 60000; the A-7D's is about 28,000 at 1400 px);
#   - every fold (<details>) has a summary and the beforeprint event opens
#     them all (the page's print handler), afterprint closing them again;
# then screenshots at both widths, and, when this Chromium can print, a PDF
# under print emulation that must be a non-empty PDF with as many pages as
# the same page with every fold open (a printed report holds everything).  The screenshots and
# the PDF go beside the report folder, as REPORT_DIR.screenshot-1400.png,
# REPORT_DIR.screenshot-800.png and REPORT_DIR.print.pdf: a file left inside
# the folder would make it no longer a loadhq report, which the next
# `loadhq report` refuses to replace (docs/report.md).  Installs
# chromium-headless-shell with apt-get when no Chromium is there.
#   scripts/check-report-browser.sh [REPORT_DIR]     (default: report/)
# Without an index.html in REPORT_DIR it first runs `loadhq report` there.
# A page must show at least MIN_IMAGES figures (default 10, as the A-7D's and
# the F-16's do; a smaller package's page may set it lower) and 8 sections.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/report}
browser=$(command -v chromium-headless-shell || command -v chromium || true)
if [ -z "$browser" ]; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q chromium-headless-shell >/dev/null
    browser=$(command -v chromium-headless-shell)
fi
if [ ! -f "$dir/index.html" ]; then
    bash "$root/scripts/build.sh" >/dev/null
    "$root/build/loadhq" report "$root/data/a7d.yaml" --out "$dir" 2>/dev/null
fi
dir=$(cd "$dir" && pwd)
# The checking page must sit in the folder to read the report's DOM (a
# same-directory file: URL); it is removed on exit, before anything else
# could take the folder for a report.
check="$dir/.browser-check.html"
log=$(mktemp)
opened="$dir/.browser-check-open.html"
trap 'rm -f "$check" "$opened" "$log"' EXIT
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --allow-file-access-from-files
       --virtual-time-budget=30000)
status=0
min_images=${MIN_IMAGES:-10}
max_height=${MAX_HEIGHT_PX:-60000}

# One width: a page that loads the report in a frame WIDTH px wide and
# inspects it once every figure has loaded or failed.
inspect() {
    local width=$1
    cat >"$check" <<HTML
<!DOCTYPE html><html><body style="margin:0"><pre id="result">not loaded</pre>
<iframe id="f" src="index.html" style="border:0;width:${width}px;height:900px"></iframe>
<script>
function path(e) {
  var s = e.tagName.toLowerCase();
  if (e.id) s += '#' + e.id;
  if (typeof e.className === 'string' && e.className) s += '.' + e.className.split(' ').join('.');
  return s;
}
function clipped(e, w) { /* inside a box that scrolls or clips its overflow */
  for (var a = e.parentElement; a && a !== w.document.body; a = a.parentElement) {
    var o = w.getComputedStyle(a).overflowX;
    if (o !== 'visible') return true;
  }
  return false;
}
document.getElementById('f').addEventListener('load', function () {
  var out = document.getElementById('result'), w = this.contentWindow, d = this.contentDocument;
  try {
    var im = Array.prototype.slice.call(d.images);
    im.forEach(function (i) { i.loading = 'eager'; });
    Promise.all(im.map(function (i) {
      return i.decode().then(function () { return null; },
                             function () { return i.getAttribute('src'); });
    })).then(function (r) {
      var bad = im.filter(function (i, k) { return r[k] !== null || i.naturalWidth === 0; })
                  .map(function (i) { return i.getAttribute('src'); });
      var de = d.documentElement, cw = de.clientWidth, sw = de.scrollWidth, worst = null, wr = 0;
      if (sw > cw) {
        var all = d.body.getElementsByTagName('*');
        for (var k = 0; k < all.length; k++) {
          var rr = all[k].getBoundingClientRect().right;
          if (rr > cw + 0.5 && rr > wr && !clipped(all[k], w)) { wr = rr; worst = all[k]; }
        }
      }
      var figs = d.querySelectorAll('figure'), nocap = 0;
      for (var f = 0; f < figs.length; f++) {
        var c = figs[f].querySelector('figcaption'), g = figs[f].querySelector('img');
        if (!c || !c.textContent.trim() || !g || !g.getAttribute('alt')) nocap++;
      }
      var folds = d.querySelectorAll('details'), nosum = 0, shut = 0, reclosed = 0;
      var height = de.scrollHeight;
      for (var q = 0; q < folds.length; q++) {
        var su = folds[q].querySelector(':scope > summary');
        if (!su || !su.textContent.trim()) nosum++;
      }
      var was = Array.prototype.map.call(folds, function (x) { return x.open; });
      w.dispatchEvent(new w.Event('beforeprint'));
      for (var q = 0; q < folds.length; q++) if (!folds[q].open) shut++;
      w.dispatchEvent(new w.Event('afterprint'));
      for (var q = 0; q < folds.length; q++) if (folds[q].open !== was[q]) reclosed++;
      out.textContent = 'height=' + height + ' folds=' + folds.length + ' unsummarized=' + nosum +
        ' closed-in-print=' + shut + ' not-restored=' + reclosed +
        ' images=' + im.length + ' broken=' + bad.length +
        ' sections=' + d.querySelectorAll('h2').length + ' scroll=' + sw + ' client=' + cw +
        ' uncaptioned=' + nocap + ' outside-figure=' + d.querySelectorAll('img:not(figure img)').length +
        (bad.length ? ' first-broken=' + bad[0] : '') +
        (worst ? ' widest=' + path(worst) + ':' + Math.round(wr) + 'px' : '') + ' end';
    });
  } catch (e) { out.textContent = 'error ' + e; }
});
</script></body></html>
HTML
    timeout 120 "$browser" "${flags[@]}" --window-size=$((width + 40)),1000 \
        --enable-logging=stderr --v=0 --dump-dom "file://$check" 2>"$log" |
        grep -o '<pre id="result">[^<]*' | sed 's/.*>//'
}

field() { local v=${1#*" $2="}; echo "${v%% *}"; }

for width in 1400 800; do
    result=$(inspect "$width")
    console=$(grep -c 'CONSOLE.*index.html' "$log" || true)
    shot="$dir.screenshot-$width.png"
    rm -f "$shot"
    timeout 120 "$browser" "${flags[@]}" --window-size="$width",2400 --screenshot="$shot" \
        "file://$dir/index.html" >/dev/null 2>&1 || true
    echo "headless Chromium at $width px: $result console-messages=$console screenshot=$shot"
    case "$result" in
        height=*' end') ;;
        *) echo "FAIL: the report did not load at $width px" >&2; status=1; continue ;;
    esac
    height=$(field " $result" height); nosum=$(field "$result" unsummarized)
    shut=$(field "$result" closed-in-print); restored=$(field "$result" not-restored)
    if [ "$height" -gt "$max_height" ]; then
        echo "FAIL: the page is $height px tall at $width px (MAX_HEIGHT_PX $max_height)" >&2
        status=1
    fi
    if [ "$nosum" -ne 0 ] || [ "$shut" -ne 0 ] || [ "$restored" -ne 0 ]; then
        echo "FAIL: folds: $nosum without a summary, $shut not opened by beforeprint," \
             "$restored not as before after afterprint" >&2; status=1
    fi
    n_img=$(field "$result" images); broken=$(field "$result" broken)
    sections=$(field "$result" sections); sw=$(field "$result" scroll); cw=$(field "$result" client)
    nocap=$(field "$result" uncaptioned); bare=$(field "$result" outside-figure)
    if [ "$broken" -ne 0 ]; then
        echo "FAIL: $broken figures do not decode at $width px" >&2; status=1
    fi
    if [ "$n_img" -lt "$min_images" ] || [ "$sections" -lt 8 ]; then
        echo "FAIL: $n_img images, $sections sections" >&2; status=1
    fi
    if [ "$console" -ne 0 ]; then
        echo "FAIL: $console console messages at $width px:" >&2
        grep 'CONSOLE.*index.html' "$log" | head -3 >&2; status=1
    fi
    if [ "$sw" -gt "$cw" ]; then
        echo "FAIL: the page overflows at $width px (scrollWidth $sw > clientWidth $cw);" \
             "widest: $(field "$result" widest)" >&2; status=1
    fi
    if [ "$nocap" -ne 0 ] || [ "$bare" -ne 0 ]; then
        echo "FAIL: $nocap figures without caption or alt text, $bare images outside a" \
             "<figure>" >&2; status=1
    fi
    [ -s "$shot" ] || { echo "FAIL: no screenshot at $width px" >&2; status=1; }
done

# Print emulation: Chromium lays the page out for paper (the @media print
# style sheet) and writes a PDF
pdf="$dir.print.pdf"
rm -f "$pdf"
# (every headless Chromium since 59 has --print-to-pdf).
timeout 120 "$browser" "${flags[@]}" --no-pdf-header-footer --print-to-pdf="$pdf" \
    "file://$dir/index.html" >/dev/null 2>&1 || true
# The pages of a PDF: Chromium's writer gives each page object "/Type /Page".
pages() { grep -ac '/Type */Page\b' "$1" || true; }
if [ -s "$pdf" ] && [ "$(head -c 5 "$pdf")" = "%PDF-" ]; then
    # Everything printed: the same page with every fold open (the open
    # attribute on each <details>, the page's own handler and print style
    # sheet aside) must not print more pages.  Closed and unprinted, the
    # A-7D's folds would leave 32 of its 125 pages.
    sed 's/<details class="fold" id="\([^"]*\)">/<details class="fold" id="\1" open>/g' \
        "$dir/index.html" >"$opened"
    ref="$dir.print-open.pdf"
    rm -f "$ref"
    timeout 120 "$browser" "${flags[@]}" --no-pdf-header-footer --print-to-pdf="$ref" \
        "file://$opened" >/dev/null 2>&1 || true
    np=$(pages "$pdf"); nr=$(pages "$ref")
    rm -f "$ref"
    echo "print emulation: $pdf ($(stat -c %s "$pdf") bytes, $np pages; every fold open: $nr pages)"
    if [ "$nr" -eq 0 ] || [ "$np" -lt "$nr" ]; then
        echo "FAIL: the printed page leaves out folded content ($np pages, $nr with every" \
             "fold open)" >&2; status=1
    fi
else
    echo "FAIL: --print-to-pdf wrote no PDF ($pdf)" >&2; status=1
fi
exit $status
