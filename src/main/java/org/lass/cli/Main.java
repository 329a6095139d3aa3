package org.lass.cli;

public final class Main {
    public static void main(String[] args) {
        System.out.println("lass");
    }
}
