// The interface in Polish: every English string the interface shows (app/state/messages.hpp's tr()),
// with its Polish. A string added to the interface gets its line here (the tests fail without).
#include "app/state/messages_pl.hpp"

#include <initializer_list>

#include "app/state/messages.hpp"

namespace eggshade {

namespace {

// The panel's sections, dialogs, file browser and toasts.
const std::vector<Translation>& polishPanelWords() {
  static const std::vector<Translation> table = {
      // Menus.
      {"File", "Plik"},
      {"Open...", "Otwórz..."},
      {"Open Recent", "Otwórz ostatnie"},
      {"Save", "Zapisz"},
      {"Save As...", "Zapisz jako..."},
      {"Screenshot", "Zrzut ekranu"},
      {"Quit", "Zakończ"},
      {"Edit", "Edycja"},
      {"Undo", "Cofnij"},
      {"Redo", "Ponów"},
      {"Reset camera", "Przywróć kamerę"},
      {"Reset lights", "Przywróć światła"},
      {"Reset all to defaults", "Przywróć wszystko do domyślnych"},
      {"View", "Widok"},
      {"Panel", "Panel"},
      {"Wireframe", "Siatka"},
      {"Normals", "Normalne"},
      {"Light markers", "Znaczniki świateł"},
      {"Normals as colours", "Normalne jako kolory"},
      {"Animate lights", "Animuj światła"},
      {"UI scale: %d %%", "Skala interfejsu: %d %%"},
      {"Bigger", "Większy"},
      {"Smaller", "Mniejszy"},
      {"Normal size", "Normalny rozmiar"},
      {"Expand all sections", "Rozwiń wszystkie sekcje"},
      {"Collapse all sections", "Zwiń wszystkie sekcje"},
      // Section headers.
      {"Shaders", "Shadery"},
      {"Lessons", "Lekcje"},
      {"Shading", "Cieniowanie"},
      {"Comparison", "Porównanie"},
      {"Probe", "Sonda"},
      {"Material", "Materiał"},
      {"Lights", "Światła"},
      {"Camera", "Kamera"},
      {"Scene", "Scena"},
      {"Stats", "Statystyki"},
      {"Controls", "Sterowanie"},
      // Lessons.
      {"Lesson %d of %d", "Lekcja %d z %d"},
      {"previous", "poprzednia"},
      {"next", "następna"},
      {"leave the lesson (the scene before it comes back)", "zakończ lekcję (wraca scena sprzed niej)"},
      {"Try:", "Spróbuj:"},
      {"language", "język"},
      {"Starts from the example scene %s (Scene, Examples).",
       "Zaczyna od przykładowej sceny %s (Scena, Przykłady)."},
      // Shading.
      {"Gouraud", "Gouraud"},
      {"Phong", "Phong"},
      {"Flat", "Płaskie"},
      {"Analytic", "Analityczne"},
      {"Gouraud (per vertex)", "Gouraud (w wierzchołkach)"},
      {"Phong (per fragment)", "Phong (na piksel)"},
      {"Flat (per face)", "Płaskie (na ścianę)"},
      {"Analytic (exact normal)", "Analityczne (dokładna normalna)"},
      {"Blinn (half vector N.H)", "Blinn (wektor połówkowy N.H)"},
      {"Phong (reflection R.V)", "Phong (odbicie R.V)"},
      {"specular", "zwierciadlana"},
      {"all", "wszystkie"},
      {"ambient", "otoczenia"},
      {"diffuse", "rozproszona"},
      {"sRGB output", "wyjście sRGB"},
      {"subdivisions", "podziały"},
      {"animate lights", "animuj światła"},
      {"background", "tło"},
      {"global ambient", "globalne otoczenie"},
      {"%s / %s / %s / %s. Gouraud: the equation at the vertices, colours interpolated. Phong: normals "
       "interpolated, the equation per pixel. Flat: one normal per triangle. Analytic: Phong with the egg's "
       "exact normal at each pixel, so what is left of the error is the flat facets'. In a comparison %s, "
       "%s, %s and %s set the side under the pointer (both sides when it is over neither).",
       "%s / %s / %s / %s. Gouraud: równanie w wierzchołkach, kolory interpolowane. Phong: normalne "
       "interpolowane, równanie w każdym pikselu. Płaskie: jedna normalna na trójkąt. Analityczne: Phong "
       "z dokładną normalną jajka w każdym pikselu, więc z błędu zostają tylko płaskie ścianki. W "
       "porównaniu %s, %s, %s i %s ustawiają stronę pod kursorem (obie, gdy kursor nie jest nad żadną)."},
      {"Which part of the equation is drawn, summed over the lights, in every shading mode: ambient "
       "(with emission and the global ambient), diffuse or specular. The three add up to all. A view "
       "option: not saved in the scene.",
       "Która część równania jest rysowana, zsumowana po światłach, w każdym trybie cieniowania: "
       "otoczenia (z emisją i globalnym otoczeniem), rozproszona albo zwierciadlana. Trzy razem dają "
       "wszystkie. Opcja widoku: nie zapisuje się w scenie."},
      {"Replaces the lighting by the shading normal as a colour, RGB = N*0.5+0.5 (+x red, +y green, "
       "+z blue): a wrong normal at a pole or along the seam shows as a jump in hue.",
       "Zastępuje oświetlenie normalną jako kolorem, RGB = N*0.5+0.5 (+x czerwony, +y zielony, "
       "+z niebieski): zła normalna na biegunie albo wzdłuż szwu widać jako skok barwy."},
      {"Encodes the final colour with the sRGB curve, as GL_FRAMEBUFFER_SRGB does. Off, like the "
       "legacy pipeline of the lab.",
       "Koduje końcowy kolor krzywą sRGB, jak GL_FRAMEBUFFER_SRGB. Wyłączone, jak w starym potoku "
       "z laboratorium."},
      {"The (u,v) square split into N x N steps; the mesh is rebuilt at once. Even, %d to %d "
       "(click the number to type one, Enter applies it).",
       "Kwadrat (u,v) podzielony na N x N kroków; siatka jest od razu budowana na nowo. Parzysta, "
       "od %d do %d (kliknij liczbę, aby ją wpisać; Enter zatwierdza)."},
      {"The lights orbit the egg (the only time the viewer redraws without input). A view: the scene "
       "is not changed, and the lights are back where they were when it stops.",
       "Światła krążą wokół jajka (tylko wtedy przeglądarka rysuje bez działań użytkownika). Widok: "
       "scena się nie zmienia, a po zatrzymaniu światła wracają na swoje miejsca."},
      // Shaders.
      {"watching %s (checked %d times a second)", "obserwuję %s (sprawdzane %d razy na sekundę)"},
      {"compiled: the programs in use are the files there",
       "skompilowane: używane programy pochodzą z tych plików"},
      {"the last edit does not compile: the last good programs stay in use",
       "ostatnia zmiana się nie kompiluje: zostają ostatnie dobre programy"},
      // Material.
      {"custom", "własny"},
      {"preset", "gotowy"},
      {"emission", "emisja"},
      {"shininess", "połysk"},
      {"report default", "domyślny z raportu"},
      {"brass", "mosiądz"},
      {"bronze", "brąz"},
      {"polished bronze", "polerowany brąz"},
      {"chrome", "chrom"},
      {"copper", "miedź"},
      {"gold", "złoto"},
      {"silver", "srebro"},
      {"pewter", "cyna"},
      {"emerald", "szmaragd"},
      {"jade", "jadeit"},
      {"obsidian", "obsydian"},
      {"pearl", "perła"},
      {"ruby", "rubin"},
      {"turquoise", "turkus"},
      {"black plastic", "czarny plastik"},
      {"red plastic", "czerwony plastik"},
      {"white plastic", "biały plastik"},
      {"black rubber", "czarna guma"},
      {"Classic values from McReynolds & Blythe, Advanced Graphics Programming Using OpenGL (2005) / "
       "SIGGRAPH '97 course \"Programming with OpenGL: Advanced Rendering\"; shininess = table x 128.",
       "Klasyczne wartości z McReynolds i Blythe, Advanced Graphics Programming Using OpenGL (2005) / "
       "kurs SIGGRAPH '97 \"Programming with OpenGL: Advanced Rendering\"; połysk = tabela x 128."},
      // Camera.
      {"azimuth", "azymut"},
      {"elevation", "wysokość"},
      {"distance", "odległość"},
      {"fov", "kąt widzenia"},
      // Stats.
      {"frame: %.2f ms (drawn only when something changes)", "klatka: %.2f ms (rysowana tylko po zmianie)"},
      {"triangles: %zu", "trójkąty: %zu"},
      {"framebuffer: %d x %d, MSAA %s", "bufor ramki: %d x %d, MSAA %s"},
      {"off", "wył."},
      {" (debug)", " (debugowanie)"},
      {"font: %s", "czcionka: %s"},
      {"Click a slider's number (or Ctrl+click the slider) to type a value; Enter applies it.",
       "Kliknij liczbę suwaka (albo Ctrl+klik na suwaku), aby wpisać wartość; Enter ją zatwierdza."},
      // Comparison.
      {"single view", "jeden widok"},
      {"side by side", "obok siebie"},
      {"wipe (a divider)", "kurtyna (przesuwany podział)"},
      {"difference", "różnica"},
      {"Reference", "Odniesienie"},
      {"reference (Phong, N = 1024)", "odniesienie (Phong, N = 1024)"},
      {"left", "lewa"},
      {"right", "prawa"},
      {"left specular", "lewa: odbicie"},
      {"right specular", "prawa: odbicie"},
      {"the scene's", "jak w scenie"},
      {"divider", "podział"},
      {"gain", "wzmocnienie"},
      {"mean %.2f, max %s (8-bit)", "średnio %.2f, najwięcej %s (8-bitowych)"},
      {"over 4: %.1f %%, over 16: %.1f %% of %zu egg pixels",
       "ponad 4: %.1f %%, ponad 16: %.1f %% z %zu pikseli jajka"},
      {"%s: mean %.2f, max %s, %.1f %% over 16", "%s: średnio %.2f, najwięcej %s, %.1f %% ponad 16"},
      {"measuring error against N...", "mierzę błąd względem N..."},
      {"error against N", "błąd względem N"},
      {"mean error (8-bit steps)", "średni błąd (kroki 8-bitowe)"},
      {"subdivisions N (log scale)", "podziały N (skala logarytmiczna)"},
      {"measured for the scene as it was: press the button again",
       "zmierzone dla sceny sprzed zmian: naciśnij przycisk jeszcze raz"},
      {"Two eggs with the same camera and lights (%s), one egg split by a divider you can drag "
       "(wipe), or |left - right| per pixel as a heat map (%s). Reference: Phong on a mesh of "
       "N = %d, fine enough to be the ground truth: with it on one side the difference is the "
       "other side's error.",
       "Dwa jajka z tą samą kamerą i światłami (%s), jedno jajko przedzielone przesuwanym podziałem "
       "(kurtyna) albo |lewa - prawa| w każdym pikselu jako mapa cieplna (%s). Odniesienie: Phong na "
       "siatce N = %d, dość gęstej, by być wzorcem: gdy jest po jednej stronie, różnica jest "
       "błędem drugiej strony."},
      {"For this scene: the mean difference of Gouraud, of Phong and of Analytic from the reference "
       "(Phong at N = %d), in 8-bit steps, for N = %d to %d. Phong converges much faster; what is left "
       "of Analytic's error is the flat facets'. Measured in the background, one image between frames.",
       "Dla tej sceny: średnia różnica Gourauda, Phonga i cieniowania analitycznego od odniesienia "
       "(Phong przy N = %d), w krokach 8-bitowych, dla N od %d do %d. Phong zbiega dużo szybciej; z "
       "błędu analitycznego zostają tylko płaskie ścianki. Mierzone w tle, jeden obraz między "
       "klatkami."},
      // The unsaved-changes dialog.
      {"Unsaved changes", "Niezapisane zmiany"},
      {"The default scene", "Domyślna scena"},
      {"%s has unsaved changes.", "%s ma niezapisane zmiany."},
      // Your scene and the lessons (docs/viewer.md): the dialog, the browser and Save in a lesson.
      {"Your own scene (%s, the one leaving the lesson brings back) has unsaved changes.",
       "Twoja własna scena (%s, ta, do której wraca się po wyjściu z lekcji) ma niezapisane zmiany."},
      {"the default scene", "domyślna scena"},
      {"Save a copy of the lesson's scene", "Zapisz kopię sceny lekcji"},
      {"Save your own scene (the one before the lesson)", "Zapisz własną scenę (tę sprzed lekcji)"},
      {"saved a copy of the lesson's scene:", "zapisano kopię sceny lekcji:"},
      {"Save a copy of the lesson...", "Zapisz kopię lekcji..."},
      {"is your own scene (leaving the lesson brings it back): choose another name for the lesson's copy",
       "to Twoja własna scena (wraca po wyjściu z lekcji): wybierz inną nazwę dla kopii lekcji"},
      {"the built-in default scene is shown instead (Esc closes this)",
       "zamiast niej pokazano wbudowaną domyślną scenę (Esc zamyka ten komunikat)"},
      {"Save them before quitting?", "Zapisać je przed wyjściem?"},
      {"Save them before opening %s?", "Zapisać je przed otwarciem %s?"},
      {"Quit without saving", "Zakończ bez zapisu"},
      {"Open without saving", "Otwórz bez zapisu"},
      // Lights.
      {"attenuation factor (0 to %.2f) against distance",
       "współczynnik tłumienia (0 do %.2f) względem odległości"},
      {"distance (scene units)", "odległość (jednostki sceny)"},
      {"1 / (constant + linear d + quadratic d^2) against the distance d.\n"
       "Green: the egg's nearest point from this light; orange: its farthest; white: the egg's centre.",
       "1 / (stały + liniowy d + kwadratowy d^2) względem odległości d.\n"
       "Zielony: najbliższy temu światłu punkt jajka; pomarańczowy: najdalszy; biały: środek jajka."},
      {"egg near %.2f: %.3f, far %.2f: %.3f", "jajko blisko %.2f: %.3f, daleko %.2f: %.3f"},
      {"%s select a light, %s solo it; right drag moves it, Ctrl+scroll changes its distance",
       "%s wybiera światło, %s zostawia tylko je; przeciąganie prawym przyciskiem je "
       "przesuwa, Ctrl+kółko zmienia jego odległość"},
      {"solo: light %d only, the others drawn off", "solo: tylko światło %d, pozostałe wyłączone w widoku"},
      {"all lights", "wszystkie światła"},
      {"Light %d (%s)%s%s", "Światło %d (%s)%s%s"},
      {"white", "białe"},
      {"mixed", "mieszane"},
      {", off", ", wyłączone"},
      {", selected", ", wybrane"},
      {"enabled", "włączone"},
      {"select", "wybierz"},
      {"remove", "usuń"},
      {"solo", "solo"},
      {"solo (on)", "solo (wł.)"},
      {"%s: draw this light alone (the scene is not changed)",
       "%s: rysuj tylko to światło (scena się nie zmienia)"},
      {"add light", "dodaj światło"},
      {"%d of %d", "%d z %d"},
      {"constant", "stały"},
      {"linear", "liniowy"},
      {"quadratic", "kwadratowy"},
      {"attenuation at the egg's centre: %.4f", "tłumienie w środku jajka: %.4f"},
      {"1 / (constant + linear d + quadratic d^2), d = the light's distance to the egg's centre. "
       "Each surface point uses its own distance.",
       "1 / (stały + liniowy d + kwadratowy d^2), d = odległość światła od środka jajka. Każdy "
       "punkt powierzchni używa własnej odległości."},
      {"light rig", "zestaw świateł"},
      {"red and blue (the report)", "czerwone i niebieskie (z raportu)"},
      {"The lab's two lights: red at the left, blue at the right (the default scene).",
       "Dwa światła z laboratorium: czerwone z lewej, niebieskie z prawej (domyślna scena)."},
      {"white key and fill", "białe główne i wypełniające"},
      {"A white key light at the upper left and a dimmer fill at the right, without fall-off: a material's "
       "own colours.",
       "Białe światło główne z lewej u góry i słabsze wypełniające z prawej, bez tłumienia: własne "
       "kolory materiału."},
      {"three-point", "trzypunktowe"},
      {"Key (upper left), fill (right, dim) and a rim light from behind at the right that outlines the egg; "
       "without fall-off.",
       "Główne (z lewej u góry), wypełniające (z prawej, słabe) i kontrowe z tyłu po prawej, które "
       "obrysowuje jajko; bez tłumienia."},
      {"one white light", "jedno białe światło"},
      {"A single white light at the upper left without fall-off, as GL_LIGHT0 of a classic "
       "OpenGL program.",
       "Jedno białe światło z lewej u góry, bez tłumienia, jak GL_LIGHT0 w klasycznym programie "
       "OpenGL."},
      {"Replaces every light. Judge a material under white light; the report's red and blue show the "
       "equation's sum over the lights. %s takes it back.",
       "Zastępuje wszystkie światła. Materiał oceniaj w białym świetle; czerwone i niebieskie z "
       "raportu pokazują sumę równania po światłach. %s cofa zmianę."},
      // Probe.
      {"probe mode: a click picks", "tryb sondy: kliknięcie wybiera"},
      {"clear", "wyczyść"},
      {"Ctrl+click the egg to explain a pixel", "Ctrl+klik na jajku objaśnia piksel"},
      {"the numbers are in the Probe window", "liczby są w oknie Sonda"},
      {"pixel (%d, %d), %s%s, terms %s", "piksel (%d, %d), %s%s, składowe %s"},
      {" half", " połowa"},
      {"the point is hidden from this camera: no pixel shows it",
       "ten punkt jest niewidoczny z tej kamery: żaden piksel go nie pokazuje"},
      {"  analytic %s", "  analityczna %s"},
      {"light %d   d %.3f   att %.4f", "światło %d   d %.3f   tł %.4f"},
      {" amb  %s", " otocz %s"},
      {" dif  %s", " rozpr %s"},
      {" spec %s", " zwier %s"},
      {"emis+glob %s", "emis+glob %s"},
      {"material emission + global ambient x material ambient",
       "emisja materiału + globalne otoczenie x otoczenie materiału"},
      {"total     %s", "suma      %s"},
      {"written   (%3d, %3d, %3d)", "zapisane  (%3d, %3d, %3d)"},
      {"normals view: the pixel shows N*0.5+0.5 = (%.0f, %.0f, %.0f), not the lighting",
       "widok normalnych: piksel pokazuje N*0.5+0.5 = (%.0f, %.0f, %.0f), nie oświetlenie"},
      {"per pixel (%3.0f, %3.0f, %3.0f) = total x 255", "w pikselu (%3.0f, %3.0f, %3.0f) = suma x 255"},
      {"written   (%3d, %3d, %3d) read back", "zapisane  (%3d, %3d, %3d) odczytane"},
      {"vertices  (%3d, %3d, %3d) interpolated", "wierzch.  (%3d, %3d, %3d) interpolowane"},
      {"Gouraud writes the colours lit at the triangle's three vertices, clamped and "
       "interpolated, not the equation at this pixel: the per-pixel value is what Phong "
       "would write here (%s apart).",
       "Gouraud zapisuje kolory obliczone w trzech wierzchołkach trójkąta, obcięte i "
       "interpolowane, nie równanie w tym pikselu: wartość w pikselu to ta, którą zapisałby tu "
       "Phong (różnica: %s)."},
      {"agree within one 8-bit step: the shader wrote this equation",
       "zgodne co do jednego kroku 8-bitowego: shader zapisał to równanie"},
      {"differ by %s (the pixel straddles the egg's outline?)",
       "różnią się o %s (piksel leży na krawędzi jajka?)"},
      // Scene.
      {"file: %s%s", "plik: %s%s"},
      {"(built-in default)", "(wbudowana domyślna)"},
      {"  (unsaved changes)", "  (niezapisane zmiany)"},
      {"path", "ścieżka"},
      {"Type a path and press Enter to open it (%s focuses this field).",
       "Wpisz ścieżkę i naciśnij Enter, aby ją otworzyć (%s przenosi tu kursor)."},
      {"recent", "ostatnie"},
      {"open a recent file", "otwórz ostatni plik"},
      {"examples", "przykłady"},
      {"no example scenes found (see man eggshade, FILES)",
       "nie znaleziono przykładowych scen (zob. man eggshade, FILES)"},
      {"reset all to defaults", "przywróć wszystko do domyślnych"},
      {"The built-in default scene and view; the file on disk is not touched until you save, and %s "
       "takes the reset back.",
       "Wbudowana domyślna scena i widok; plik na dysku zmienia się dopiero przy zapisie, a %s "
       "cofa przywrócenie."},
      {"no example scenes in this page", "ta strona nie ma przykładowych scen"},
      {"A scene file from your disk; or drop one on the page.",
       "Plik sceny z dysku; albo upuść go na stronę."},
      {"save", "zapisz"},
      {"Downloads the scene as a file (your browser's downloads).",
       "Pobiera scenę jako plik (do pobranych plików przeglądarki)."},
      {"Downloads what the canvas shows, panel included, as a PNG.",
       "Pobiera to, co widać na płótnie, razem z panelem, jako PNG."},
      {"copy link", "kopiuj odnośnik"},
      // The page's link box and its error line's link (platform/browser_page.cpp).
      {"Copying the link…", "Kopiowanie odnośnika…"},
      {"Link copied to the clipboard:", "Odnośnik skopiowany do schowka:"},
      {"Copy this link (the browser did not allow the clipboard):",
       "Skopiuj ten odnośnik (przeglądarka nie pozwoliła na schowek):"},
      {"close", "zamknij"},
      {"the link is under the page (and on the clipboard where the browser allows)",
       "odnośnik jest pod stroną (i w schowku, jeśli przeglądarka pozwala)"},
      {"A link to this page that carries the scene (#scene=) and the comparison's view: whoever "
       "opens it sees what you see.",
       "Odnośnik do tej strony, który niesie scenę (#scene=) i widok porównania: kto go otworzy, "
       "zobaczy to, co ty."},
      {"The built-in default scene and view.", "Wbudowana domyślna scena i widok."},
      // The file browser.
      {"no recent files", "brak ostatnich plików"},
      {"\n(no longer there)", "\n(już go tam nie ma)"},
      {"Save scene as", "Zapisz scenę jako"},
      {"Open scene", "Otwórz scenę"},
      {"Up", "W górę"},
      {"the parent folder (Backspace)", "folder nadrzędny (Backspace)"},
      {"Home", "Katalog domowy"},
      {"Working folder", "Folder roboczy"},
      {"Examples", "Przykłady"},
      {"no example scenes installed", "brak zainstalowanych przykładowych scen"},
      {"only the first %zu entries are listed (%zu more): type a name to open another",
       "pokazano tylko pierwsze %zu pozycji (jest jeszcze %zu): wpisz nazwę, aby otworzyć inną"},
      {": a file name needs a name before .json", ": nazwa pliku potrzebuje nazwy przed .json"},
      {": cannot save there: ", ": nie można tam zapisać: "},
      {"not a directory", "to nie jest folder"},
      {"no folders or scene files here", "brak tu folderów i plików scen"},
      {"Open", "Otwórz"},
      {"Cancel", "Anuluj"},
      {"name", "nazwa"},
      {"file name", "nazwa pliku"},
      {"a file name or path", "nazwa pliku albo ścieżka"},
      {"%s exists: replace it?", "%s już istnieje: zastąpić?"},
      {"Replace", "Zastąp"},
      {"Keep it", "Zostaw"},
      // Changes (the undo list's names) and toasts.
      {"shading", "cieniowanie"},
      {"specular model", "model odbicia"},
      {"material", "materiał"},
      {"lights", "światła"},
      {"light %d", "światło %d"},
      {"camera", "kamera"},
      {"nothing", "nic"},
      {"scene", "scena"},
      {"reset all", "przywrócenie wszystkiego"},
      {"reset lights", "przywrócenie świateł"},
      {"opened", "otwarto"},
      {"saved", "zapisano"},
      {"nothing to undo", "nie ma czego cofnąć"},
      {"undo:", "cofnięto:"},
      {"nothing to redo", "nie ma czego ponowić"},
      {"redo:", "ponowiono:"},
      {"UI scale", "skala interfejsu"},
      {"screenshot saved:", "zrzut ekranu zapisany:"},
      // The panel's widgets.
      {"click to type a value; Enter applies it, Esc cancels",
       "kliknij, aby wpisać wartość; Enter zatwierdza, Esc anuluje"},
      {"exactly", "dokładnie"},
      {"drag, or double-click to type", "przeciągnij albo kliknij dwukrotnie, aby wpisać"},
      {"red", "czerwony"},
      {"green", "zielony"},
      {"blue", "niebieski"},
      {"drag, or double-click to type (0 and up, above 1 allowed)",
       "przeciągnij albo kliknij dwukrotnie, aby wpisać (od 0 w górę, ponad 1 dozwolone)"},
      {"pick a colour (0-1)", "wybierz kolor (0-1)"},
  };
  return table;
}

}  // namespace

const std::vector<Translation>& polishTranslations() {
  static const std::vector<Translation> table = [] {
    std::vector<Translation> all = polishPanelWords();
    for (const std::vector<Translation>* more : {&polishControlWords(), &polishExportWords()})
      all.insert(all.end(), more->begin(), more->end());
    return all;
  }();
  return table;
}

const std::vector<PluralTranslation>& polishPlurals() {
  static const std::vector<PluralTranslation> table = {
      {"%d step", "%d steps", "%d krok", "%d kroki", "%d kroków"},
      {"%d light", "%d lights", "%d światło", "%d światła", "%d świateł"},
      {"%d frame", "%d frames", "%d klatka", "%d klatki", "%d klatek"},
      {"%d triangle", "%d triangles", "%d trójkąt", "%d trójkąty", "%d trójkątów"},
      {"%d short lesson, setting up the egg and the view for one idea of the lab.",
       "%d short lessons, each setting up the egg and the view for one idea of the lab.",
       "%d krótka lekcja; ustawia jajko i widok pod jedną myśl z laboratorium.",
       "%d krótkie lekcje; każda ustawia jajko i widok pod jedną myśl z laboratorium.",
       "%d krótkich lekcji; każda ustawia jajko i widok pod jedną myśl z laboratorium."},
  };
  return table;
}

}  // namespace eggshade
