#include "sim/rollout/html_report.h"

#include <cstdio>

namespace emnav::sim {

namespace {

std::string num(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse}th,td{padding:3px 10px;border-bottom:1px solid #ddd;text-align:left}
th{cursor:pointer;background:#f0f0f0;user-select:none}th.asc:after{content:" \25B2"}th.desc:after{content:" \25BC"}
td.n{text-align:right;font-variant-numeric:tabular-nums}
.text{max-width:60em;background:#f7f7f2;padding:.6em 1em;border-left:4px solid #888;white-space:pre-wrap}
.turn{margin:.2em 0}.navigator{color:#1a4fa0}.oracle{color:#8a3a00}
#step{font-weight:bold}img.step{max-width:100%;border:1px solid #ccc}img.pano{max-width:100%;margin-top:4px}
input[type=range]{width:40em;max-width:90%}.thumbs img{height:60px;margin:2px;border:1px solid #ccc;cursor:pointer}
</style>)";

}  // namespace

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  return o;
}

std::string indexHtml(const std::vector<ReportRow>& rows, const std::string& title) {
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + htmlEscape(title) + "</title>" +
                  kStyle + "</head><body>\n<h1>" + htmlEscape(title) + "</h1>\n<p>" + std::to_string(rows.size()) +
                  " episodes. Click a column header to sort.</p>\n<table id=\"episodes\"><thead><tr>"
                  "<th data-type=\"s\">episode</th><th data-type=\"s\">task</th><th data-type=\"s\">scan</th>"
                  "<th data-type=\"n\">steps</th><th data-type=\"n\">SR</th><th data-type=\"n\">SPL</th>"
                  "<th data-type=\"n\">NDH progress</th><th data-type=\"n\">path length (m)</th>"
                  "<th data-type=\"n\">NE (m)</th></tr></thead><tbody>\n";
  for (const auto& r : rows) {
    auto cell = [](double v, int d) { return "<td class=\"n\" data-v=\"" + num(v, 6) + "\">" + num(v, d) + "</td>"; };
    h += "<tr><td data-v=\"" + htmlEscape(r.id) + "\"><a href=\"" + htmlEscape(r.folder) + "/index.html\">" +
         htmlEscape(r.id) + "</a></td><td data-v=\"" + r.task + "\">" + r.task + "</td><td data-v=\"" +
         htmlEscape(r.scan) + "\">" + htmlEscape(r.scan) + "</td>" + cell(r.steps, 0) + cell(r.sr, 0) + cell(r.spl, 3) +
         (r.ndh ? cell(r.progress, 2) : std::string("<td class=\"n\" data-v=\"-1e9\">-</td>")) + cell(r.pl, 2) +
         cell(r.ne, 2) + "</tr>\n";
  }
  h += R"(</tbody></table>
<script>
(function(){
  var t=document.getElementById('episodes'), ths=t.tHead.rows[0].cells;
  for (let i=0;i<ths.length;i++) ths[i].addEventListener('click',function(){
    var asc=!this.classList.contains('asc');
    for (const th of ths) th.classList.remove('asc','desc');
    this.classList.add(asc?'asc':'desc');
    var num=this.dataset.type==='n', body=t.tBodies[0], rows=Array.from(body.rows);
    rows.sort(function(a,b){
      var x=a.cells[i].dataset.v, y=b.cells[i].dataset.v;
      var c=num?(parseFloat(x)-parseFloat(y)):x.localeCompare(y,undefined,{numeric:true});
      return asc?c:-c;});
    rows.forEach(function(r){body.appendChild(r);});
  });
  document.body.dataset.ready='1';
})();
</script>
</body></html>
)";
  return h;
}

std::string episodeHtml(const nlohmann::json& e) {
  const std::string id = e.value("id", "");
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>episode " + htmlEscape(id) + "</title>" +
                  kStyle + "</head><body>\n<p><a href=\"../../index.html\">&larr; all episodes</a></p>\n" +
                  "<h1>episode " + htmlEscape(id) + "</h1>\n<p>" + htmlEscape(e.value("task", "")) + " &middot; scan " +
                  htmlEscape(e.value("scan", "")) + " &middot; policy " + htmlEscape(e.value("policy", "")) +
                  (e.value("continuous", false) ? " &middot; continuous motion" : "") + "</p>\n";
  if (e.contains("dialog")) {
    h += "<div class=\"text\" id=\"text\"><div class=\"turn\"><b>target:</b> " + htmlEscape(e.value("target", "")) +
         "</div>";
    for (const auto& t : e["dialog"])
      h += "<div class=\"turn " + htmlEscape(t.value("role", "")) + "\"><b>" + htmlEscape(t.value("role", "")) +
           ":</b> " + htmlEscape(t.value("message", "")) + "</div>";
    h += "</div>\n";
  } else {
    h += "<div class=\"text\" id=\"text\">" + htmlEscape(e.value("instruction", "")) + "</div>\n";
  }
  const auto& m = e["metrics"];
  h += "<table id=\"metrics\"><tr>";
  for (const char* k : {"sr", "spl", "progress", "pl", "ne", "osr", "ndtw", "sdtw", "cls"})
    if (m.contains(k)) h += std::string("<th>") + k + "</th>";
  h += "</tr><tr>";
  for (const char* k : {"sr", "spl", "progress", "pl", "ne", "osr", "ndtw", "sdtw", "cls"})
    if (m.contains(k)) h += "<td class=\"n\">" + num(m[k].get<double>(), 3) + "</td>";
  h += "</tr></table>\n";

  const auto& steps = e["steps"];
  const int n = int(steps.size());
  h += "<p><a href=\"rollout.gif\">animation (GIF)</a> &middot; <a href=\"map.png\">map</a> &middot; "
       "<a href=\"episode.json\">episode.json</a></p>\n";
  h += "<p><input type=\"range\" id=\"slider\" min=\"0\" max=\"" + std::to_string(std::max(0, n - 1)) +
       "\" value=\"0\"> <span id=\"step\"></span></p>\n";
  const std::string first = n ? steps[0].value("image", "") : "";
  const std::string first_pano = n ? steps[0].value("panorama", "") : "";
  h += "<div><img class=\"step\" id=\"view\" src=\"" + htmlEscape(first) + "\" alt=\"step image\"></div>\n";
  h += "<div><img class=\"pano\" id=\"pano\" src=\"" + htmlEscape(first_pano) + "\" alt=\"panorama\"></div>\n";
  h += "<p id=\"action\"></p>\n<div class=\"thumbs\" id=\"thumbs\">";
  for (int i = 0; i < n; ++i)
    h += "<img src=\"" + htmlEscape(steps[i].value("image", "")) + "\" data-step=\"" + std::to_string(i) +
         "\" alt=\"step " + std::to_string(i) + "\">";
  h += "</div>\n<script>\nvar steps=[";
  for (int i = 0; i < n; ++i) {
    const auto& s = steps[i];
    std::string act = s.value("action", "");
    if (s.contains("next_viewpoint")) act += " to " + s["next_viewpoint"].get<std::string>();
    if (s.value("collided", false)) act += " (collided)";
    nlohmann::json js = {{"image", s.value("image", "")},
                         {"pano", s.value("panorama", "")},
                         {"vp", s.value("viewpoint", "")},
                         {"action", act}};
    h += (i ? "," : "") + js.dump();
  }
  h += R"(];
var slider=document.getElementById('slider');
function show(i){var s=steps[i]; if(!s) return; slider.value=i;
  document.getElementById('view').src=s.image; document.getElementById('pano').src=s.pano;
  document.getElementById('step').textContent='step '+i+' / '+(steps.length-1)+' at '+s.vp;
  document.getElementById('action').textContent='action: '+s.action;}
slider.addEventListener('input',function(){show(+slider.value);});
document.getElementById('thumbs').addEventListener('click',function(ev){if(ev.target.dataset.step) show(+ev.target.dataset.step);});
document.addEventListener('keydown',function(ev){if(ev.key==='ArrowRight') show(Math.min(steps.length-1,+slider.value+1));
  if(ev.key==='ArrowLeft') show(Math.max(0,+slider.value-1));});
show(0);
</script>
</body></html>
)";
  return h;
}

}  // namespace emnav::sim
