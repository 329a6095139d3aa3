<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.lass</groupId>
  <artifactId>lass</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>lass: learned adaptive supersampling for Sunflow</name>
  <licenses>
    <license><name>GPL-3.0-or-later</name></license>
  </licenses>

  <properties>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <maven.compiler.release>17</maven.compiler.release>
    <!-- The Debian build of Sunflow (package libsunflow-java). Override with -Dsunflow.jar=... or SUNFLOW_JAR. -->
    <sunflow.jar>/usr/share/java/sunflow.jar</sunflow.jar>
    <sunflow.version>0.07.2-debian</sunflow.version>
    <weka.version>3.8.7</weka.version>
    <janino.version>3.1.12</janino.version>
    <junit.version>5.14.2</junit.version>
    <jmh.version>1.37</jmh.version>
    <!-- Spark for `lass spark` (provided: never on the plain render classpath; see README). -->
    <spark.version>4.0.2</spark.version>
    <scala.binary.version>2.13</scala.binary.version>
    <!-- What Spark needs opened on Java 17: the one list. The Spark tests run it in the test JVM; the
         build copies it into org/lass/spark/add-opens.txt (a filtered resource), which the launcher
         reads for ./lass spark and the Spark driver for its executors (spark.JavaOpens). -->
    <spark.opens>--add-opens=java.base/java.lang=ALL-UNNAMED --add-opens=java.base/java.lang.invoke=ALL-UNNAMED --add-opens=java.base/java.lang.reflect=ALL-UNNAMED --add-opens=java.base/java.io=ALL-UNNAMED --add-opens=java.base/java.net=ALL-UNNAMED --add-opens=java.base/java.nio=ALL-UNNAMED --add-opens=java.base/java.util=ALL-UNNAMED --add-opens=java.base/java.util.concurrent=ALL-UNNAMED --add-opens=java.base/sun.nio.ch=ALL-UNNAMED --add-opens=java.base/sun.nio.cs=ALL-UNNAMED --add-opens=java.base/sun.security.action=ALL-UNNAMED --add-opens=java.base/sun.util.calendar=ALL-UNNAMED</spark.opens>
    <!-- Test logging without jqwik's INFO notes (src/test/resources/logging.properties). -->
    <surefire.logging>-Djava.util.logging.config.file=${project.basedir}/src/test/resources/logging.properties</surefire.logging>
    <surefire.argLine>-Xmx1g -Djava.awt.headless=true ${spark.opens} ${surefire.logging}</surefire.argLine>
    <!-- Lets parallel builds in one checkout use separate output folders (-Dlass.buildDir=...). -->
    <lass.buildDir>${project.basedir}/target</lass.buildDir>
  </properties>

  <profiles>
    <profile>
      <id>sunflow-from-env</id>
      <activation><property><name>env.SUNFLOW_JAR</name></property></activation>
      <properties><sunflow.jar>${env.SUNFLOW_JAR}</sunflow.jar></properties>
    </profile>
    <profile>
      <!-- mvn -Pspark-submit package: target/lass-spark-submit.jar, lass and its runtime jars in one
           (Spark itself left out: the cluster provides it), for spark-submit. -->
      <id>spark-submit</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-shade-plugin</artifactId>
            <version>3.6.0</version>
            <executions>
              <execution>
                <phase>package</phase>
                <goals><goal>shade</goal></goals>
                <configuration>
                  <shadedArtifactAttached>true</shadedArtifactAttached>
                  <shadedClassifierName>spark-submit</shadedClassifierName>
                  <finalName>lass-spark-submit</finalName>
                  <createDependencyReducedPom>false</createDependencyReducedPom>
                  <artifactSet>
                    <excludes>
                      <exclude>org.openjdk.jmh:*</exclude>
                      <exclude>net.sf.jopt-simple:*</exclude>
                    </excludes>
                  </artifactSet>
                  <filters>
                    <filter>
                      <artifact>*:*</artifact>
                      <excludes>
                        <exclude>META-INF/*.SF</exclude>
                        <exclude>META-INF/*.DSA</exclude>
                        <exclude>META-INF/*.RSA</exclude>
                        <exclude>META-INF/MANIFEST.MF</exclude>
                      </excludes>
                    </filter>
                  </filters>
                  <transformers>
                    <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                      <mainClass>org.lass.cli.Main</mainClass>
                    </transformer>
                    <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                  </transformers>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <profile>
      <!-- Real-window GUI test under Xvfb; ./lass test turns this on when a display exists. -->
      <id>gui</id>
      <properties><surefire.argLine>-Xmx1g ${spark.opens} ${surefire.logging}</surefire.argLine></properties>
    </profile>
  </profiles>

  <dependencies>
    <dependency>
      <groupId>org.sunflow</groupId>
      <artifactId>sunflow</artifactId>
      <version>${sunflow.version}</version>
    </dependency>
    <dependency>
      <groupId>nz.ac.waikato.cms.weka</groupId>
      <artifactId>weka-stable</artifactId>
      <version>${weka.version}</version>
    </dependency>
    <dependency>
      <groupId>org.codehaus.janino</groupId>
      <artifactId>janino</artifactId>
      <version>${janino.version}</version>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>4.7.7</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>2.23.0</version>
    </dependency>
    <dependency>
      <groupId>me.tongfei</groupId>
      <artifactId>progressbar</artifactId>
      <version>0.10.2</version>
    </dependency>
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
      <version>1.5.6</version>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
      <version>${jmh.version}</version>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <version>${jmh.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.apache.spark</groupId>
      <artifactId>spark-core_${scala.binary.version}</artifactId>
      <version>${spark.version}</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <!-- Spark 4.0.2 brings jackson-module-scala 2.18, which refuses lass's jackson-databind 2.23:
           the module of the same Jackson line, with Spark. -->
      <groupId>com.fasterxml.jackson.module</groupId>
      <artifactId>jackson-module-scala_${scala.binary.version}</artifactId>
      <version>2.23.0</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <version>1.9.3</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <directory>${lass.buildDir}</directory>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
        <excludes>
          <exclude>org/lass/spark/add-opens.txt</exclude>
          <exclude>org/lass/cli/version.properties</exclude>
        </excludes>
      </resource>
      <resource>
        <!-- Only these are filtered: they receive ${spark.opens} and ${project.version}. -->
        <directory>src/main/resources</directory>
        <filtering>true</filtering>
        <includes>
          <include>org/lass/spark/add-opens.txt</include>
          <include>org/lass/cli/version.properties</include>
        </includes>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <!-- Make the system Sunflow jar an ordinary dependency: `mvn validate` (run first by ./lass)
             installs it into the local repository; a missing jar stops here naming its path. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-install-plugin</artifactId>
        <version>3.1.2</version>
        <executions>
          <execution>
            <id>install-sunflow</id>
            <phase>validate</phase>
            <goals><goal>install-file</goal></goals>
            <configuration>
              <file>${sunflow.jar}</file>
              <groupId>org.sunflow</groupId>
              <artifactId>sunflow</artifactId>
              <version>${sunflow.version}</version>
              <packaging>jar</packaging>
              <generatePom>true</generatePom>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <release>17</release>
          <compilerArgs><arg>-Xlint:all,-serial,-processing,-options</arg></compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <argLine>${surefire.argLine}</argLine>
          <trimStackTrace>true</trimStackTrace>
          <systemPropertyVariables>
            <lass.project.dir>${project.basedir}</lass.project.dir>
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
        <executions>
          <execution>
            <!-- Before the tests, which check it (LauncherClasspathTest). -->
            <id>runtime-classpath</id>
            <phase>process-test-classes</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <outputFile>${project.build.directory}/classpath.txt</outputFile>
              <includeScope>runtime</includeScope>
              <!-- netlib's "all" is a pom: on the classpath, Weka's class discovery reads it as a
                   jar and prints a ZipException's stack trace (e.g. for classifier rf). -->
              <excludeTypes>pom</excludeTypes>
            </configuration>
          </execution>
          <execution>
            <!-- Spark's jars, for ./lass spark only (provided scope keeps them off the render path). -->
            <id>spark-classpath</id>
            <phase>package</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <outputFile>${project.build.directory}/spark-classpath.txt</outputFile>
              <includeScope>provided</includeScope>
              <excludeTypes>pom</excludeTypes>
              <excludeArtifactIds>jmh-generator-annprocess</excludeArtifactIds>
            </configuration>
          </execution>
          <execution>
            <!-- Runtime and Spark jars for the standalone-cluster test's SPARK_HOME/jars. -->
            <id>cluster-test-classpath</id>
            <phase>process-test-classes</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <outputFile>${project.build.directory}/cluster-test-classpath.txt</outputFile>
              <includeScope>compile</includeScope>
              <excludeTypes>pom</excludeTypes>
              <excludeArtifactIds>jmh-generator-annprocess</excludeArtifactIds>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
        <configuration>
          <archive>
            <manifest><mainClass>org.lass.cli.Main</mainClass></manifest>
          </archive>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
