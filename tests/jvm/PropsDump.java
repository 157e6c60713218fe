import java.io.*;
import java.nio.charset.StandardCharsets;
import java.util.*;

// Prints what java.util.Properties.load makes of a file: one JSON object per key, sorted,
// or {"error": ...} when load throws. Used to cross-check the TypeScript lexer.
public class PropsDump {
  static String q(String s) {
    StringBuilder b = new StringBuilder("\"");
    for (char c : s.toCharArray()) {
      if (c == '"' || c == '\\') b.append('\\').append(c);
      else if (c < 0x20 || c > 0x7e) b.append(String.format("\\u%04x", (int) c));
      else b.append(c);
    }
    return b.append('"').toString();
  }
  public static void main(String[] args) throws Exception {
    StringBuilder out = new StringBuilder("[");
    for (int f = 0; f < args.length; f++) {
      Properties p = new Properties();
      String json;
      try (Reader r = new InputStreamReader(new FileInputStream(args[f]), StandardCharsets.UTF_8)) {
        p.load(r);
        TreeMap<String, String> m = new TreeMap<>();
        for (String k : p.stringPropertyNames()) m.put(k, p.getProperty(k));
        StringBuilder b = new StringBuilder("{\"props\":{");
        boolean first = true;
        for (Map.Entry<String, String> e : m.entrySet()) {
          if (!first) b.append(',');
          first = false;
          b.append(q(e.getKey())).append(':').append(q(e.getValue()));
        }
        json = b.append("}}").toString();
      } catch (IllegalArgumentException e) {
        json = "{\"error\":" + q(String.valueOf(e.getMessage())) + "}";
      }
      if (f > 0) out.append(',');
      out.append(json);
    }
    System.out.println(out.append(']'));
  }
}
