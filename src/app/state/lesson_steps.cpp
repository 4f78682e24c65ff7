// The lessons' steps (docs/viewer.md "Presentation mode"): what PgDn goes through in front of a
// class, each a caption (a title and one line) and what it changes of its lesson's scene and view.
#include <cassert>
#include <iterator>
#include <vector>

#include "app/state/lessons.hpp"
#include "app/state/viewer_state.hpp"

namespace eggshade {
namespace {

const std::vector<LessonStep> kSteps[] = {
    // 1 The three terms.
    {{{"All three terms", "Wszystkie trzy składowe"},
      {"Ambient, diffuse and specular light added up: the report's whole equation.",
       "Światło otoczenia, rozproszone i odbite razem: całe równanie ze sprawozdania."}},
     {{"Ambient alone", "Samo otoczenie"},
      {"The same everywhere: the ambient term knows nothing of N, L or V.",
       "Wszędzie takie samo: składowa otoczenia nie zależy od N, L ani V."},
      [](Scene&, ViewOptions& v) { v.comparison.terms = kAmbientTerm; }},
     {{"Diffuse alone", "Samo rozproszenie"},
      {"Brightest where the surface faces the light: max(N·L, 0).",
       "Najjaśniej tam, gdzie powierzchnia jest zwrócona do światła: max(N·L, 0)."},
      [](Scene&, ViewOptions& v) { v.comparison.terms = kDiffuseTerm; }},
     {{"Specular alone, the lights moving", "Samo odbicie, światła w ruchu"},
      {"The highlights follow the lights as they sweep round the egg.",
       "Odblaski podążają za światłami, które krążą wokół jajka."},
      [](Scene&, ViewOptions& v) {
        v.comparison.terms = kSpecularTerm;
        v.animateLights = true;
      }}},
    // 2 Moving the observer and the lights.
    {{{"Seen from the front", "Widok z przodu"},
      {"Two lights, red and blue, and the camera in front of the egg.",
       "Dwa światła, czerwone i niebieskie, i kamera przed jajkiem."}},
     {{"The observer moves", "Obserwator się przesuwa"},
      {"The camera has moved up: the diffuse shading stays, the highlights slide.",
       "Kamera przesunęła się w górę: cieniowanie rozproszone zostaje, odblaski się przesuwają."},
      [](Scene& s, ViewOptions&) { s.camera.elevation = 50; }},
     {{"The lights move", "Światła się przesuwają"},
      {"The lights orbit the egg: the diffuse and the specular terms both follow them.",
       "Światła krążą wokół jajka: za nimi idą obie składowe, rozproszona i zwierciadlana."},
      [](Scene&, ViewOptions& v) { v.animateLights = true; }}},
    // 3 Attenuation with distance.
    {{{"A near light", "Bliskie światło"},
      {"A white light 9 units from the egg's centre, fading as 1 / (1 + 0.15·d + 0.02·d²).",
       "Białe światło 9 jednostek od środka jajka, słabnące jak 1 / (1 + 0,15·d + 0,02·d²)."}},
     {{"Twice as far", "Dwa razy dalej"},
      {"At twice the distance the light is much weaker, and more even across the egg.",
       "Z dwa razy większej odległości światło jest dużo słabsze i bardziej równe na całym jajku."},
      [](Scene& s, ViewOptions&) { s.lights[0].distance = 18; }},
     {{"Without the quadratic term", "Bez składnika kwadratowego"},
      {"As far, with the linear term alone: the light fades much less with distance.",
       "Tak samo daleko, z samym składnikiem liniowym: światło słabnie dużo mniej z odległością."},
      [](Scene& s, ViewOptions&) {
        s.lights[0].distance = 18;
        s.lights[0].attenuation.quadratic = 0;
      }}},
    // 4 Gouraud's lost highlight.
    {{{"N = 8: the highlight is lost", "N = 8: odblask znika"},
      {"On a coarse mesh the Gouraud egg misses the highlights that Phong shows.",
       "Na rzadkiej siatce jajko Gourauda gubi odblaski, które pokazuje Phong."}},
     {{"N grows from 4 to 64", "N rośnie od 4 do 64"},
      {"As the mesh gets finer the Gouraud highlight comes back.",
       "W miarę zagęszczania siatki odblask Gourauda wraca."},
      [](Scene& s, ViewOptions&) { s.subdivisions = 64; },
      4,
      6.0},
     {{"Where the two differ", "Gdzie się różnią"},
      {"|Gouraud − Phong| at N = 8: the error is largest at the highlights.",
       "|Gouraud − Phong| przy N = 8: błąd jest największy w odblaskach."},
      [](Scene&, ViewOptions& v) { v.comparison.layout = Layout::Difference; }}},
    // 5 Flat and Gouraud: Mach bands.
    {{{"Facets and bands", "Ścianki i pasma"},
      {"Flat shows the facets; Gouraud hides them, but light and dark bands remain.",
       "Płaskie pokazuje ścianki; Gouraud je ukrywa, ale zostają jasne i ciemne pasma."}},
     {{"A finer mesh", "Gęstsza siatka"},
      {"At N = 32 the facets shrink and the bands grow fainter.",
       "Przy N = 32 ścianki maleją, a pasma słabną."},
      [](Scene& s, ViewOptions&) { s.subdivisions = 32; }},
     {{"Phong for contrast", "Phong dla porównania"},
      {"Phong interpolates the normal, not the colour: no bands at the edges.",
       "Phong interpoluje normalną, nie kolor: na krawędziach nie ma pasm."},
      [](Scene&, ViewOptions& v) {
        v.comparison.left = SideShading::Gouraud;
        v.comparison.right = SideShading::Phong;
      }}},
    // 6 Blinn and Phong specular, and shininess.
    {{{"Blinn beside Phong", "Blinn obok Phonga"},
      {"At shininess 20 Blinn's highlight is wider than Phong's.",
       "Przy połysku 20 odblask Blinna jest szerszy niż Phonga."}},
     {{"Shininess 100", "Połysk 100"},
      {"Higher shininess: both highlights smaller and sharper, Blinn's still the wider.",
       "Większy połysk: oba odblaski mniejsze i ostrzejsze, Blinna wciąż szerszy."},
      [](Scene& s, ViewOptions&) { s.material.shininess = 100; }},
     {{"The light moves", "Światło się przesuwa"},
      {"As the light sweeps round, the two models keep their difference.",
       "Gdy światło krąży, oba modele zachowują swoją różnicę."},
      [](Scene&, ViewOptions& v) { v.animateLights = true; }}},
    // 7 The exact normal: what remains.
    {{{"Analytic beside the reference", "Analityczne obok odniesienia"},
      {"The exact normal at N = 8: the highlight is in place, the outline is a polygon.",
       "Dokładna normalna przy N = 8: odblask jest na miejscu, kontur jest wielokątem."}},
     {{"Phong beside the reference", "Phong obok odniesienia"},
      {"With interpolated normals the highlight moves and changes its shape.",
       "Z interpolowanymi normalnymi odblask się przesuwa i zmienia kształt."},
      [](Scene&, ViewOptions& v) { v.comparison.left = SideShading::Phong; }},
     {{"What is left", "Co zostaje"},
      {"|Analytic − reference|: only the flat facets and the polygon outline.",
       "|Analityczne − odniesienie|: tylko płaskie ścianki i wielokątny kontur."},
      [](Scene&, ViewOptions& v) { v.comparison.layout = Layout::Difference; }}},
};

}  // namespace

const std::vector<LessonStep>& lessonSteps(int index) {
  static_assert(std::size(kSteps) == 7, "a list of steps for each lesson");
  assert(index >= 0 && index < lessonCount());
  return kSteps[index];
}

}  // namespace eggshade
