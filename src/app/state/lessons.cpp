// The lessons' scenes and texts. Each setUp starts from the defaults and changes only what the
// lesson is about, so what the student sees is explained by the text beside it.
#include "app/state/lessons.hpp"

#include <iterator>

#include "app/state/viewer_state.hpp"

namespace eggshade {
namespace {

Light whiteLight(double azimuth, double elevation, double distance) {
  Light l = defaultLight(0);
  l.diffuse = {1, 1, 1};
  l.azimuth = azimuth;
  l.elevation = elevation;
  l.distance = distance;
  return l;
}

// The report's red and blue lights at full strength on its white material clip a quarter of the
// egg to 255, and a clipped patch shows no shading to learn from (tests/gl/test_lessons.cpp keeps
// every lesson under 1 %): the lessons that show them take the lights' diffuse to 70 % and their
// specular to half, and the material's ambient to 60 %.
void withoutClipping(Scene& s) {
  for (Light& l : s.lights) l.diffuse *= 0.7, l.specular *= 0.5;
  s.material.ambient *= 0.6;
}

const Lesson kLessons[] = {
    {{"The three terms", "Trzy składowe oświetlenia"},
     {"The egg is lit by ambient, diffuse and specular light. Press T to see each term alone (the "
      "report's figures 1 to 3): ambient is flat, diffuse follows N·L, and the specular highlight "
      "moves with the observer.",
      "Jajko oświetla światło otoczenia, rozproszone i odbite. Naciśnij T, aby zobaczyć każdą "
      "składową osobno (rysunki 1–3 ze sprawozdania): otoczenie jest płaskie, rozproszenie zależy "
      "od N·L, a odblask przesuwa się razem z obserwatorem."},
     {"Press T: all, then ambient, diffuse, specular, and all again.",
      "Naciskaj T: wszystko, potem otoczenie, rozproszenie, odbicie i znów wszystko."},
     [](Scene& s, ViewOptions&) {
       s.subdivisions = 64;
       s.camera.distance = 18;
       withoutClipping(s);
     },
     "lab-report"},
    {{"Moving the observer and the lights", "Ruch obserwatora i świateł"},
     {"Drag with the left button to orbit the camera: the diffuse shading stays where it is on the "
      "egg, but the highlights slide across it, because the specular term depends on where you "
      "stand. Drag with the right button to move the selected light: both terms follow it.",
      "Przeciągnij lewym przyciskiem, aby obrócić kamerę: cieniowanie rozproszone zostaje na jajku, "
      "ale odblaski się przesuwają, bo składowa zwierciadlana zależy od położenia obserwatora. "
      "Przeciągnij prawym przyciskiem, aby przesunąć wybrane światło: obie składowe idą za nim."},
     {"Select a light with 1 or 2, then drag with the right button; compare with a left drag.",
      "Wybierz światło klawiszem 1 lub 2 i przeciągnij prawym przyciskiem; porównaj z przeciąganiem lewym "
      "przyciskiem."},
     [](Scene& s, ViewOptions& v) {
       s.subdivisions = 64;
       withoutClipping(s);
       v.lightMarkers = true;
     }},
    {{"Attenuation with distance", "Tłumienie z odległością"},
     {"A point light weakens with distance as 1 / (constant + linear·d + quadratic·d²). This white "
      "light has strong linear and quadratic terms: the side of the egg nearer to it is brighter, "
      "and the plot under the light in the Lights section marks the egg's nearest and farthest "
      "points on the curve.",
      "Światło punktowe słabnie z odległością jak 1 / (stały + liniowy·d + kwadratowy·d²). To białe "
      "światło ma duże współczynniki liniowy i kwadratowy: bliższa mu strona jajka jest jaśniejsza, "
      "a wykres pod światłem w sekcji Światła zaznacza na krzywej najbliższy i najdalszy punkt "
      "jajka."},
     {"Ctrl+scroll moves the light away and back; change the three coefficients and watch the curve.",
      "Ctrl+kółko oddala i przybliża światło; zmieniaj trzy współczynniki i patrz na krzywą."},
     [](Scene& s, ViewOptions& v) {
       s.subdivisions = 64;
       s.lights = {whiteLight(-60, 20, 9)};
       s.lights[0].attenuation = {1, 0.15, 0.02};
       v.lightMarkers = true;
     }},
    {{"Gouraud's lost highlight", "Zgubiony odblask Gourauda"},
     {"Gouraud evaluates the lighting only at the vertices and interpolates the colours, so a "
      "highlight that falls between vertices is lost; Phong interpolates the normal and lights every "
      "pixel. On this coarse mesh (N = 8) the Gouraud egg has lost its highlights.",
      "Gouraud liczy oświetlenie tylko w wierzchołkach i interpoluje kolory, więc odblask, który "
      "wypada między wierzchołkami, znika; Phong interpoluje normalną i oświetla każdy piksel. Na tej "
      "rzadkiej siatce (N = 8) jajko Gourauda straciło odblaski."},
     {"Raise the subdivisions slider and watch them come back on the Gouraud egg; press D for the "
      "difference, and make one side the reference.",
      "Zwiększaj podział suwakiem podziały i patrz, jak wracają na jajku Gourauda; D pokazuje "
      "różnicę, a jedna ze stron może być odniesieniem (Odniesienie)."},
     [](Scene& s, ViewOptions& v) {
       s.subdivisions = 8;
       v.comparison.layout = Layout::Side;
       v.comparison.left = SideShading::Gouraud;
       v.comparison.right = SideShading::Phong;
     },
     "lost-highlight"},
    {{"Flat and Gouraud: Mach bands", "Płaskie i Gouraud: pasma Macha"},
     {"Flat shading gives each triangle one normal, so the egg shows its facets. Gouraud "
      "interpolates the colours across each triangle and the facets go, but where the slope of the "
      "brightness changes at the edges the eye sees light and dark bands: Mach bands.",
      "Cieniowanie płaskie (Płaskie, F) daje każdemu trójkątowi jedną normalną, więc widać ścianki. Gouraud "
      "interpoluje kolory wewnątrz trójkątów i ścianki znikają, ale tam, gdzie na krawędziach zmienia "
      "się nachylenie jasności, oko widzi jasne i ciemne pasma: pasma Macha."},
     {"Look along the edges of the Gouraud egg; press P with the pointer over an egg to give that "
      "side Phong shading, which has none.",
      "Przyjrzyj się krawędziom jajka Gourauda; P ze wskaźnikiem nad jajkiem daje tej stronie "
      "cieniowanie Phonga, które ich nie ma."},
     [](Scene& s, ViewOptions& v) {
       s.subdivisions = 12;
       s.lights = {whiteLight(-30, 25, 12)};
       // Below full white, so that the brightest facets stay under 255: a clipped facet has no
       // band to show.
       s.lights[0].diffuse = {0.85, 0.85, 0.85};
       s.material.ambient = {0.6, 0.6, 0.6};
       s.material.diffuse = {0.8, 0.8, 0.8};
       s.material.shininess = 8;
       s.material.specular = {0.3, 0.3, 0.3};
       v.comparison.layout = Layout::Side;
       v.comparison.left = SideShading::Flat;
       v.comparison.right = SideShading::Gouraud;
     }},
    {{"Blinn and Phong specular, and shininess", "Odbicie Blinna i Phonga, połysk"},
     {"The specular term is max(N·H, 0)^shininess with Blinn's half vector H, or "
      "max(R·V, 0)^shininess with Phong's reflection vector R. Both eggs are Phong-shaded, each lit "
      "with one of the two models (its label says which): at the same shininess Blinn's highlight "
      "is wider; the higher the shininess, the smaller and sharper both highlights.",
      "Składowa zwierciadlana to max(N·H, 0)^połysk z wektorem połówkowym H Blinna albo "
      "max(R·V, 0)^połysk z wektorem odbicia R Phonga. Oba jajka są cieniowane metodą Phonga, każde "
      "z innym modelem odbicia (mówi o tym jego podpis): przy tym samym połysku odblask Blinna jest "
      "szerszy; im większy połysk, tym mniejsze i ostrzejsze oba odblaski."},
     {"Drag the material's shininess from 5 to 128 and compare the two highlights; press D to see "
      "where they differ.",
      "Przeciągnij połysk materiału od 5 do 128 i porównaj oba odblaski; D pokazuje, gdzie się "
      "różnią."},
     [](Scene& s, ViewOptions& v) {
       s.subdivisions = 64;
       // A grey-blue material under a light below full white: the two highlights and the diffuse
       // shading around them stay under 255, so neither egg is washed out.
       s.lights = {whiteLight(-25, 20, 10)};
       s.lights[0].diffuse = s.lights[0].specular = {0.8, 0.8, 0.8};
       s.material.ambient = {0.3, 0.3, 0.35};
       s.material.diffuse = {0.45, 0.45, 0.55};
       s.material.specular = {0.8, 0.8, 0.8};
       s.camera.distance = 18;
       v.comparison.layout = Layout::Side;
       v.comparison.left = {SideShading::Phong, SpecularModel::Blinn};
       v.comparison.right = {SideShading::Phong, SpecularModel::Phong};
     }},
    {{"The exact normal: what remains", "Dokładna normalna: co zostaje"},
     {"On a coarse mesh Phong has two errors: its normals are interpolated between the vertices, and "
      "its triangles are flat. The analytic shading (A) lights each pixel with the egg's exact normal, "
      "so it has only the second: beside the reference (Phong at N = 1024) its highlight is in place, "
      "and what still differs is the facets' points and the polygon of the outline.",
      "Na rzadkiej siatce Phong ma dwa błędy: normalne są interpolowane między wierzchołkami, a "
      "trójkąty są płaskie. Cieniowanie analityczne (A) oświetla każdy piksel dokładną normalną "
      "jajka, więc ma tylko drugi: obok odniesienia (Phong przy N = 1024) jego odblask jest na "
      "miejscu, a różnią się jeszcze punkty ścianek i wielokąt konturu."},
     {"Press D for the difference from the reference, then P with the pointer over the analytic egg "
      "to see how much more Phong misses; raise the subdivisions and watch the rest go.",
      "D pokazuje różnicę od odniesienia, a P ze wskaźnikiem nad jajkiem analitycznym pokazuje, ile "
      "więcej traci Phong; zwiększaj podziały i patrz, jak znika reszta."},
     [](Scene& s, ViewOptions& v) {
       s.subdivisions = 8;
       withoutClipping(s);
       v.comparison.layout = Layout::Side;
       v.comparison.left = SideShading::Analytic;
       v.comparison.right = SideShading::Reference;
     }},
};

}  // namespace

int lessonCount() { return static_cast<int>(std::size(kLessons)); }
const Lesson& lesson(int index) { return kLessons[index]; }

}  // namespace eggshade
